% -*- texinfo -*-
% @deftypefn  {} {} gfst
% @deftypefnx {} {@var{v} =} gfst ()
% gfst 0.1.0: the ground flutter simulation test in Octave, over the C library
% libgfst.  Without an output, print this list of the functions by area; @var{v} is
% the version.  Each function has its own help (@code{help gfst_sscs}).
% (This text is made from the package's INDEX by @code{make contents}.)
%
% @strong{Modal models}
% @table @code
% @item gfst_modal
% Modal model of a structure from its finite-element mass and stiffness matrices.
% @item gfst_modal_from_modes
% Modal model from identified (test) modes.
% @end table
%
% @strong{Shakers and coupling (paper sec. 2)}
% @table @code
% @item gfst_shaker
% Electrodynamic shakers as single-DOF moving bodies (paper Eq. 1-3).
% @item gfst_db2gain
% Convert an amplifier gain in decibels to a linear factor: 'g = 10^(dB/20)'.
% @item gfst_sscs
% Shaker-structure coupling system (paper section 2, Eq. 7-11).
% @item gfst_coupled_modes
% Modes of the shaker-structure coupling system, lowest first.
% @item gfst_force_frf
% Force FRF of the shaker-structure coupling system: f_er / u_c (paper Eq. 19).
% @item gfst_inverse_frf
% Inverse force FRF of the coupling system: u_c / f_e (paper Eq. 23-25).
% @item gfst_sscs_ss
% State space of the shaker-structure coupling system (paper Eq. 16 and 18).
% @end table
%
% @strong{FE test articles}
% @table @code
% @item gfst_fe_plate
% Finite-element model of a flat isotropic plate with a convex quadrilateral planform.
% @item gfst_fe_beam
% Finite-element model of a straight uniform beam from P0 to P1.
% @item gfst_fe_mass
% Add point masses (sensors, shaker armatures) to a finite-element model.
% @item gfst_fe_spring
% Add grounded springs of stiffness K (a scalar or one per node) on the DOF DIR (index or name from 'fe.dof_names') of each of NODES.
% @item gfst_fe_clamp
% Clamp (fix) DOFs of a finite-element model.
% @item gfst_fe_matrices
% Sparse mass and stiffness matrices of a finite-element model.
% @item gfst_fe_interp
% Interpolate nodal fields (mode shapes) at arbitrary points with the element shape functions.
% @item gfst_fe_dof
% Row of 'gfst_fe_matrices' (and of 'mdl.Phi') of the free DOF nearest to each point, for attaching shakers and sensors at nodes.
% @item gfst_fe_plot
% Draw a nodal field U (a mode shape: one column with one row per DOF of 'gfst_fe_matrices', or of the unconstrained model) on the structure.
% @end table
%
% @strong{Ground tests (sec. 3)}
% @table @code
% @item gfst_shaker_identify
% Identify a shaker's moving body (mass, stiffness, damping) from two free-decay records.
% @item gfst_frf_estimate
% Multi-input multi-output FRF estimate from time records by Welch averaging.
% @item gfst_frf_stepped_sine
% FRF from a stepped-sine test: per step, skip the settling, correlate with the step's frequency.
% @item gfst_signal_burst_random
% Burst random excitation: frames of band-limited Gaussian noise followed by silence.
% @item gfst_signal_stepped_sine
% Stepped-sine excitation: a sine dwelling at each frequency of F_HZ in turn.
% @item gfst_signal_chirp
% Swept sine (chirp) from F0 to F1 Hz in T seconds, sampled at FS.
% @item gfst_ss_simulate
% Time response of a continuous state space to sampled inputs, discretised exactly.
% @item gfst_uff_read
% Read a universal file (UFF) as written by LMS Test.Lab, I-DEAS, NX, pyuff and other test and analysis systems.
% @item gfst_uff_write
% Write datasets to a universal file (UFF).
% @end table
%
% @strong{Aerodynamics (sec. 4.1)}
% @table @code
% @item gfst_aero_mesh
% Doublet-lattice boxes of trapezoidal lifting-surface panels (like NASTRAN CAERO1).
% @item gfst_dlm
% Doublet-lattice matrices: lifting pressure from normalwash, per reduced frequency.
% @item gfst_dlm_kernel
% Kernel numerators of the doublet-lattice method, in plain Octave (vectorised).
% @item gfst_spline_ips
% Infinite-plate (Harder-Desmarais) spline from structural points to aerodynamic points.
% @item gfst_spline_beam
% Beam spline from collinear structural points to aerodynamic points.
% @item gfst_gaf
% Generalised aerodynamic forces of a modal model by the doublet-lattice method.
% @item gfst_condensed_aero
% Condensed aerodynamic force matrix of the GFST (paper Eq. 31), without q_inf.
% @item gfst_theodorsen
% Theodorsen's unsteady aerodynamic matrix of a pitch-plunge typical section.
% @end table
%
% @strong{RFA and flutter}
% @table @code
% @item gfst_rfa
% Rational function approximation of an aerodynamic matrix tabulated over reduced frequency (paper Eq. 32): Q(p) = A0 + A1 p + A2 p^2 + D (I p - R)^-1 E p, p = s b / V (= i k on the axis)
% @item gfst_rfa_eval
% Evaluate a rational approximation from 'gfst_rfa' at reduced frequencies K: 'Qfit(:,:,j) = A0 + A1 p + A2 p^2 + D (I p - R)^-1 E p' with 'p = i k(j)'.
% @item gfst_rfa_ss
% State space of a rational aerodynamic approximation at velocity V (m/s) (paper Eq. 33): the force 'f = qinf Q(p) z' with 'p = s b / V'.
% @item gfst_flutter_pk
% Flutter by the p-k method on aerodynamic matrices tabulated over reduced frequency.
% @item gfst_flutter_ss
% Flutter from the eigenvalues of the aeroelastic state space built on a rational approximation RFA of the generalised aerodynamic forces (paper Eq. 32-33).
% @item gfst_plot_vg
% V-g and V-f diagrams of a flutter solution from 'gfst_flutter_pk' or 'gfst_flutter_ss': damping 'g = 2 real(s)/abs(s)' (top) and frequency in Hz (bottom) against velocity, one line per mode, with the flutter point marked when there is one (circle), and the divergence speed (square) when it lies i...
% @end table
%
% @strong{Flutter from the ground test's data (FRFs, identified modes)}
% @table @code
% @item gfst_flutter_frf
% Flutter from a measured structural FRF matrix and the condensed aerodynamics, by the multivariable Nyquist criterion (ground flutter boundary prediction, no modal model).
% @item gfst_plot_nyquist
% Nyquist plot of the characteristic loci of 'gfst_flutter_frf' and its flutter margin.
% @item gfst_modal_from_test
% Modal model from modes identified in a ground test at the measurement and excitation points, for p-k flutter with the condensed aerodynamic forces.
% @item gfst_flutter_frf_mc
% Monte Carlo of the FRF flutter route ('gfst_flutter_frf') over the errors of a ground test: FRF noise, point positions and identified-mode errors.
% @end table
%
% @strong{Point placement (sec. 4.2)}
% @table @code
% @item gfst_place_problem
% The problem of placing the measurement and excitation points of a GFST (paper section 4.2).
% @item gfst_place_objective
% Objective of the point placement (paper section 4.2) for measurement points IMEAS and excitation points IEXC (indices into 'prob.cand').
% @item gfst_place_points
% Choose NMEAS measurement and NEXC excitation points among the candidates of PROB ('gfst_place_problem') by a genetic algorithm that minimises 'gfst_place_objective' (paper section 4.2).
% @item gfst_place_plot
% The planform of a placement problem ('gfst_place_problem') with its aerodynamic boxes, the candidates (dots), and the chosen measurement (circles, numbered) and excitation points (triangles, numbered) of SEL ('gfst_place_points'), as in the paper's Figure 15.
% @end table
%
% @strong{Force controllers (sec. 4.3, 4.5)}
% @table @code
% @item gfst_tf_fit
% Rational MIMO transfer function fitted to an FRF over a band, by vector fitting.
% @item gfst_tf_eval
% Frequency response of a transfer-function fit of 'gfst_tf_fit'.
% @item gfst_ctrl_decoupling
% Feed-forward decoupling force controller of the paper's Eq. 34 (as corrected in PAPER-NOTES) from a fit FIT of the force FRF u_c -> f_er ('gfst_tf_fit').
% @item gfst_ctrl_inverse_fit
% Force controller fitted directly to the inverse FRF u_c / f_e (the paper's "inverse transfer function"), stable by construction.
% @item gfst_ctrl_model_inverse
% Model-based inverse force controller of the paper's Eq. 25 from the SSCS model SYS ('gfst_sscs'), as a state space u_c = Gi(s) f_e.
% @item gfst_ctrl_effect
% Control effect of a force controller on the shaker-structure system: the forces on the structure per wanted force, f_er / f_e (the paper's Figure 18).
% @end table
%
% @strong{Block diagrams}
% @table @code
% @item gfst_diagram
% An empty block diagram; or the built-in block types as an n x 2 cell @{name, help@} (the table below).
% @item gfst_block
% Add a block NAME of type TYPE with parameters to diagram D.
% @item gfst_connect
% Connect output port FROM to input port TO, each ''block.port'' with the port given by name (''y'', ''in2'') or number (''sum.2''); ''block'' alone means port 1.
% @item gfst_set_param
% Change parameters of BLOCK between runs, without rebuilding the diagram (e.g. the flow velocity V of an aerodynamic block in a sweep).
% @item gfst_simulate
% Simulate block diagram D from 0 to TFINAL with base step DT, entirely in C (one MEX call).
% @item gfst_linearize
% State-space model x' = A x + B w, z = C x + D w of diagram D at its initial state and current parameters.
% @end table
%
% @strong{The GFST loop (sec. 4.4-4.5)}
% @table @code
% @item gfst_loop
% The ground flutter simulation test (GFST) loop (paper sections 4.4-4.5).
% @item gfst_loop_diagram
% The block diagram of GFST loop LOOP ('gfst_loop') at airspeed V.
% @item gfst_loop_eig
% Eigenvalues (1/s, largest real part first) of the closed GFST loop LOOP ('gfst_loop') at airspeed V.
% @item gfst_loop_flutter
% Flutter speed and frequency of the GFST loop LOOP ('gfst_loop') in the speed bracket [VLO VHI].
% @item gfst_loop_delay
% The delay of the sampled force path of GFST loop LOOP ('gfst_loop' with ''fs'' > 0), in seconds.
% @item gfst_rt_discretise
% The sampled force path of a ground flutter simulation test: the condensed aerodynamic force of RFA at speed V (paper Eq. 33, 'f_e = qinf Q(s b/V) z_m', 'qinf = rho V^2/2') in series with the force controller CTRL (f_e to u_c), discretised at FS samples per second by the matrix exponential with a...
% @item gfst_rt_run
% Run GFST loop LOOP ('gfst_loop') at speed V (m/s) with its force path sampled at FS (Hz) for T seconds in the real-time runner 'gfst-rt-run' (a C program; 'make' builds it into build/, 'make install' into PREFIX/bin), and read its log.
% @item gfst_model_error
% Monte Carlo of the model error of a GFST: the condensed forces are built from a design model, the structure under test differs from it.
% @end table
%
% @strong{Interoperation and plots}
% @table @code
% @item gfst_to_ss
% A state-space object of the control package from a gfst state space.
% @item gfst_save_plot
% Write figure H to the PNG file FILE, creating its folder.
% @item gfst_options
% Session-wide defaults of gfst's options.
% @end table
% @seealso{gfst_sscs, gfst_dlm, gfst_diagram}
% @end deftypefn

function v = gfst ()
  if nargout == 0
    help gfst
  else
    v = '0.1.0';
  end
end

%!test
%! % every function the overview lists is a function on the path
%! names = regexp (evalc ('help gfst'), 'gfst_[a-z0-9_]+', 'match');
%! assert (numel (unique (names)) > 40);
%! for f = unique (names)
%!   assert (exist (f{1}), 2, f{1});
%! end
%!assert (gfst (), '0.1.0')
%!error <called with too many inputs> gfst (1)
