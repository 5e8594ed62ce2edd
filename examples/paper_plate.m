function P = paper_plate (points)
% P = paper_plate (): every assumed value of the paper's trapezoidal plate in one place,
% shared by the plate examples (plate_three_shakers, plate_aero, plate_flutter,
% virtual_fft_test, plate_placement).  The paper (section 3.2 and 4) gives the planform,
% thickness, material, shakers 1-2 (Table 1) and the gains; the rest is ours and marked
% (assumed).
%
% Measurement and excitation points: chosen by the genetic algorithm of the paper's
% section 4.2 (gfst_place_points, in plate_placement.m: every second FE node off the
% root as candidates, modes P.modes_kept, the infinite-plate spline, shakers at least
% 0.12 m apart and at y > 0.05 m, population 60, 150 generations, local search every 10,
% seed 1).
%   paper_plate ()          the paper's 3 shakers with 6 measurement points (J = 2.872).
%                           With 3 shakers no count of 3-12 sensors gives the ideal
%                           condensed system's flutter within 2 % of the modal one: with
%                           these points it flutters at 469 m/s, 145.2 Hz (mode 3),
%                           against 560.6 m/s, 50.9 Hz (plate_placement.m); with 8
%                           modes in the structure at 169 m/s near 290 Hz (spill-over).
%                           The modal expansion (gfst_condensed_aero 'modal') with points
%                           placed against spill-over does it with 3 x 4 points:
%                           plate_table4_modal.m.
%   paper_plate ('four')    4 shakers with 5 measurement points, the smallest counts whose
%                           ideal condensed flutter is within 2 % of the modal one
%                           (563.6 m/s, 50.8 Hz: +0.5 %); shaker 4 as shaker 3 (assumed).
%   paper_plate ('assumed') the points assumed before the placement (the condensed GAF
%                           then misses the modal one by 146 %).
  if nargin < 1
    points = 'ga';
  end

  % Planform [m]: root chord 1000 mm on y = 0 (clamped), tip chord 500 mm at span 500 mm
  % (paper).  Straight trailing edge at x = 1, leading edge swept back (assumed).
  P.root_chord = 1.0;
  P.tip_chord = 0.5;
  P.span = 0.5;
  P.corners = [0 0; 1.0 0; 1.0 0.5; 0.5 0.5];   % counter-clockwise; edge 1 = root
  P.thick = 0.008;                              % 8 mm (paper)
  P.E = 71e9; P.nu = 0.33; P.rho = 2700;        % aluminium alloy (assumed typical values)
  P.nx = 32; P.ny = 16;                         % FE mesh, MITC4 elements
  P.nmodes = 8;                                 % structural modes of the FE examples
  % Modes of the GFST model (point placement, condensed forces, flutter of the loop):
  % modes 1-4 (31-188 Hz) give the 8-mode modal-GAF flutter speed within 0.1 %.
  P.modes_kept = 1:4;
  P.zeta = 0.01;                                % modal damping (assumed)

  % Shakers 1-2: Table 1; 3: a TV 51110-class exciter with values between the two
  % identified units (assumed).  Gains: paper, section 3.2.
  P.shaker_name = {'TIRA S 511-M (Table 1)', 'TIRA TV 51110-M (Table 1)', ...
                   'TV 51110-class (assumed)'};
  P.m_c = [0.153 0.238 0.200];                  % kg
  P.k_c = [6340.5 8439.8 7400];                 % N/m
  P.c_c = [2.056 3.048 2.5];                    % N s/m
  P.gain_db = [16.3 28.2 25.6];
  % Amplifier corner [Hz] of a(s) = s/(s + 2 pi fa): the paper says TIRA amplifiers are flat
  % above about 5 Hz, which puts the corner a decade lower (MB: ~0.1 Hz); fa = 5 Hz would
  % still add 7 deg of phase at 40 Hz and distort every controller (PAPER-NOTES, Eq. 2).
  P.fa = [0.5 0.5 0.5];
  P.m_sensor = 0.023;                           % Kistler 9712B250 force sensor [kg]
  % Excitation (shaker) points, where the GFST applies the condensed aerodynamic forces,
  % and measurement (displacement) points [m]: see the header.
  switch points
    case 'ga'
      P.xy_exc = [0.890625 0.125; 0.4921875 0.1875; 0.82421875 0.4375];
      P.xy_meas = [0.2890625 0.125; 1 0.125; 1 0.25; 0.375 0.375; 0.6875 0.5; 0.96875 0.5];
    case 'four'
      P.xy_exc = [0.8359375 0.125; 0.390625 0.1875; 0.61328125 0.4375; 0.9296875 0.4375];
      P.xy_meas = [0.35546875 0.0625; 1 0.1875; 0.3984375 0.3125; 0.68359375 0.4375; 1 0.4375];
      P.shaker_name{4} = 'TV 51110-class (assumed)';
      P.m_c(4) = P.m_c(3); P.k_c(4) = P.k_c(3); P.c_c(4) = P.c_c(3);
      P.gain_db(4) = P.gain_db(3); P.fa(4) = P.fa(3);
    case 'assumed'
      % near the tip's leading and trailing edges and at mid-span; two chordwise rows
      P.xy_exc = [0.60 0.45; 0.95 0.45; 0.70 0.25];
      P.xy_meas = [0.55 0.48; 0.78 0.48; 0.97 0.48; 0.35 0.30; 0.65 0.30; 0.95 0.30];
    otherwise
      error ('gfst:badValue', 'paper_plate: points must be ''ga'', ''four'' or ''assumed''');
  end

  % Aerodynamics: one CAERO1-like panel on the planform (DLM), incompressible flow
  % (the paper gives neither Mach number nor air density; assumed).  The clamped root
  % stands at a wall: symmetric image at y = 0 (gfst_dlm 'sym'), which lowers the flutter
  % speed by 8 %.  Mesh converged on the modal-GAF p-k flutter speed (8 modes, image,
  % sensor masses at the assumed points):
  % uniform 10 x 10 541.4 m/s, 20 x 20 553.8, 28 x 28 557.6 (it converges as 1/nspan);
  % strips clustered to the tip (sine spacing) x 12 chordwise boxes: 12 strips 556.1,
  % 16 558.2, 24 560.4, 32 561.5, 48 562.6 m/s, about 565 extrapolated; 8 -> 12 -> 16
  % chordwise boxes add 1.8, then 0.5 m/s.  24 x 12 (288 boxes) is within 1 %
  % (f_F 50.4 Hz moves by less than 0.3 %).
  P.panel = struct ('p1', [0 0 0], 'c1', P.root_chord, 'p4', [P.corners(4, 1) P.span 0], ...
                    'c4', P.tip_chord, 'nspan', 24, 'nchord', 12, ...
                    'span_div', sin (pi / 2 * linspace (0, 1, 25)));
  P.sym = 'symmetric';
  P.mach = 0;
  P.b = 0.25 * (P.root_chord + P.tip_chord);    % reference semichord: half the mean chord
  P.rho_air = 1.225;                            % sea-level air [kg/m^3] (assumed)
end
