% -*- texinfo -*-
% @deftypefn  {} {@var{res} =} gfst_model_error (@var{design}, @var{pert}, @var{nsamples}, @var{seed})
% @deftypefnx {} {@var{res} =} gfst_model_error (@dots{}, @var{name}, @var{value}, @dots{})
% @deftypefnx {} {[@var{res}, @var{h}] =} gfst_model_error (@dots{})
% Monte Carlo of the model error of a GFST: the condensed forces are built from a design
% model, the structure under test differs from it.
%
% Sample i perturbs the design's FE plate (added point masses at the shakers and at the
% sensors, a flexible clamp, scaled stiffness), takes the modes of that plant, and
% compares the flutter speed of the ideal condensed system of the plant,
% @code{Phi_e' * Qem * Phi_m} with the plant's modes at the points and the design's
% condensed forces @var{Qem}, with the plant's own modal-GAF flutter (p-k, both
% @code{gfst_flutter_pk}): @code{err(i) = V_F,condensed / V_F,plant - 1}.  This is the
% flutter error the test makes on that structure, what @code{gfst_loop} with
% @code{'plant'} simulates with the ideal controller.
%
% @var{design}: a struct with
% @table @code
% @item fe
% the design FE plate (@code{gfst_fe_plate}, clamped, with any masses the model knows)
% @item xy_meas, xy_exc
% the sensor and shaker points (n x 2)
% @item Qem, k, b
% the design's condensed forces (@code{gfst_condensed_aero}, n_exc x n_meas x numel (k))
% at the reduced frequencies k, reference semichord b
% @item aero, V, rho
% the DLM mesh (for the plant's GAF), the speeds of the p-k search, the air density
% @item mach, sym, nmodes, zeta
% optional: Mach number (0), @code{gfst_dlm}'s image ('none'), the plant's modes (8: about
% twice those a condensation keeps, so spill-over shows), modal damping (0.01)
% @end table
% @var{pert}: a struct, every field optional, each @code{[mean, standard deviation]} of a
% normal draw: @code{mass_exc} and @code{mass_meas}, point masses [kg] at each shaker and
% each sensor (drawn per point, negative draws clipped to 0); @code{stiffness}, a relative
% change of the stiffness matrix (K (1 + d)); @code{clamp}, the flexible clamp: the
% clamped nodes' rotations freed and held by springs of stiffness
% @code{10^(mean + sd * randn)} N m/rad each (the exponent drawn).  A missing field is no
% perturbation.
%
% Sample i draws from rand and randn seeded with @code{[seed; i]}, so results do not depend
% on how samples are run: through Octave's parallel package (@code{parcellfun}) when it is
% installed (Debian octave-parallel; option @code{'parallel'}: 'auto' (default), true,
% false; @code{'nproc'}), serially otherwise, with the same numbers.  Option
% @code{'samples'}: run only these sample indices (default @code{1:nsamples}).  Option
% @code{'progress'}: a line of the samples done and the time left (default: the session's
% @code{gfst_options ('progress')}).
%
% Studies that outgrow one machine: @code{'cluster', conn} runs the samples on several
% through the parallel package's cluster functions (@code{netcellfun} over the servers of
% @code{conn = pconnect (hosts)}), again with the same numbers.  Each machine runs
% @code{pserver} (not as root: the package refuses it) and must see gfst at the same
% path as the client (a shared file system); the package schedules the samples, and
% @code{network_set (conn, 'nlocaljobs', n)} sets each server's local processes.  The
% package's TLS authentication (@code{parallel_generate_srp_data}) is its default; without
% it (@code{struct ('use_tls', false)} to both) the ports 12501 and 12502 must be closed to
% the outside.  pconnect needs distinct host names: on one machine the names
% @code{'localhost'} and @code{'127.0.0.2'} (another loopback address) reach the same
% pserver as two servers (tests/octave/test_model_error_cluster.m):
% @example
% conn = pconnect (@{'node1', 'node2'@});   % pserver () running on node1 and node2
% res = gfst_model_error (design, pert, 2000, 1, 'cluster', conn);
% sclose (conn);
% @end example
%
% @var{res}: @code{err} (one per sample, NaN where a system does not flutter in V),
% @code{Vf}, @code{Vf_plant}, @code{f1_ratio} (the plant's first frequency over the
% design's), @code{median} and @code{p95} (of |err|, over the finite samples),
% @code{nominal} (err of the design itself), @code{samples}, @code{seed}, @code{parallel}
% (whether parcellfun or netcellfun ran), @code{cluster} (the number of connections of
% @code{'cluster'}, 0 without), @code{time} (s), @code{raw} (the samples' structs).
% (@code{'nominal', false} skips the design's own run: f1_ratio and nominal are then
% empty and NaN.)  With two outputs (or @code{'plot', true}) the
% histogram of err is drawn into a new figure @var{h}.
%
% Example:
% @example
% design = struct ('fe', fe, 'xy_meas', xm, 'xy_exc', xe, 'Qem', Qem, 'k', k, 'b', 0.375, ...
%                  'aero', aero, 'V', 100:5:900, 'rho', 1.225, 'sym', 'symmetric');
% pert = struct ('mass_exc', [0.2 0.02], 'stiffness', [0 0.03]);
% [res, h] = gfst_model_error (design, pert, 200, 1);
% @end example
% @seealso{gfst_condensed_aero, gfst_loop, gfst_flutter_pk}
% @end deftypefn

function [res, h] = gfst_model_error (design, pert, nsamples, seed, varargin)
  fn = 'gfst_model_error';
  if nargin < 4
    gfst_usage ('gfst_model_error');
  end
  o = gfst_opts (fn, struct ('parallel', 'auto', 'nproc', [], 'samples', [], 'plot', false, 'nominal', true, ...
                             'cluster', [], 'progress', []), varargin);
  if ~isempty (o.cluster) && ~strcmp (class (o.cluster), 'pconnections')
    error ('gfst:badType', '%s: cluster must be the connections of pconnect (Octave''s parallel package)', fn);
  end
  nsamples = gfst_check (fn, 'nsamples', nsamples, 'real', 'scalar', 'integer', 'range', [1 1e7]);
  seed = gfst_check (fn, 'seed', seed, 'real', 'scalar', 'integer', 'range', [0 2^32]);
  if isempty (o.samples)
    o.samples = 1:nsamples;
  end
  o.samples = gfst_check (fn, 'samples', o.samples, 'real', 'vector', 'integer', 'range', [1 nsamples]);
  if ~(ischar (o.parallel) && strcmpi (o.parallel, 'auto')) && ~(isscalar (o.parallel) && (islogical (o.parallel) || isnumeric (o.parallel)))
    error ('gfst:badValue', '%s: parallel must be ''auto'', true or false', fn);
  end
  d = check_design (fn, design);
  pert = check_pert (fn, pert);
  t0 = tic;
  nominal = [];
  if o.nominal
    nominal = run_sample (d, struct (), [seed; 0]);
  end
  ncl = 0;
  if ~isempty (o.cluster)
    % several machines: blocks of samples through netcellfun (the same numbers: sample i
    % seeds itself with [seed; i]); a few blocks per server keep the transfers of d few
    ncl = numel (o.cluster);
    nb = min (numel (o.samples), 4 * ncl);
    blocks = sample_blocks (o.samples, nb);
    one = @(j) gfst_model_error (d, pert, nsamples, seed, 'samples', blocks{j}, 'parallel', false, ...
                                 'nominal', false, 'progress', false);
    q = gfst_mc_cluster (one, nb, o.cluster);
    raws = cellfun (@(x) x.raw, q, 'UniformOutput', false);
    r = num2cell ([raws{:}]);
    par = true;
  elseif numel (o.samples) == 1 || isequal (o.parallel, false) || (~isempty (o.nproc) && o.nproc < 2)
    r = gfst_mc_run (@(j, s) run_sample (d, pert, [seed; o.samples(j)]), numel (o.samples), seed, ...
                     struct ('parallel', false, 'progress', o.progress, 'label', fn));
    par = false;
  else
    % parcellfun's workers are fresh Octave processes: a job is a call of this public
    % function on a block of samples (sample i seeds itself with [seed; i], so the
    % blocks do not change the numbers; few blocks keep the transfers of d few)
    np = o.nproc;
    if isempty (np)
      np = nproc ();
    end
    nb = min (numel (o.samples), 2 * max (1, np));
    blocks = sample_blocks (o.samples, nb);
    one = @(j, s) gfst_model_error (d, pert, nsamples, seed, 'samples', blocks{j}, 'parallel', false, ...
                                    'nominal', false, 'progress', false);
    [q, par] = gfst_mc_run (one, nb, seed, struct ('parallel', o.parallel, 'nproc', o.nproc, ...
                                                   'progress', o.progress, 'label', fn, ...
                                                   'weights', cellfun (@numel, blocks)));
    raws = cellfun (@(x) x.raw, q, 'UniformOutput', false);
    r = num2cell ([raws{:}]);
  end
  r = [r{:}];
  res.err = [r.err]';
  res.Vf = [r.Vf]';
  res.Vf_plant = [r.Vf_plant]';
  res.f1_ratio = [];
  res.nominal = NaN;
  if o.nominal
    res.f1_ratio = [r.f1]' / nominal.f1;
    res.nominal = nominal.err;
  end
  a = abs (res.err(isfinite (res.err)));
  res.median = NaN;
  if ~isempty (a)
    res.median = median (a);
  end
  res.p95 = quantile_hi (a, 0.95);
  res.raw = r;
  res.samples = o.samples(:)';
  res.seed = seed;
  res.parallel = par;
  res.cluster = ncl;
  res.time = toc (t0);
  h = [];
  if nargout > 1 || o.plot
    h = figure ('visible', 'off');
    e = 100 * res.err(isfinite (res.err));
    hist (e, max (5, min (30, round (sqrt (numel (e))))));
    xlabel ('flutter error of the condensed system V_F / V_{F,plant} - 1 [%]');
    ylabel ('samples');
    title (sprintf ('%d samples: median |err| %.2f %%, 95th percentile %.2f %%, nominal %+.2f %%', ...
                    numel (e), 100 * res.median, 100 * res.p95, 100 * res.nominal));
    grid on;
  end
end

function r = run_sample (d, pert, s)
% one plant: draws in a fixed order (all of them, so the stream stays aligned)
  ne = size (d.xy_exc, 1);
  nm = size (d.xy_meas, 1);
  z = zeros (ne + nm + 2, 1);
  if ~isempty (s)
    rand ('state', s);                  % eigs' start vector too: the same in any process
    randn ('state', s);
    z = randn (ne + nm + 2, 1);
  end
  fe = d.fe;
  draw = @(f, zz) pick (pert, f, zz);
  me = max (0, draw ('mass_exc', z(1:ne)));
  mm = max (0, draw ('mass_meas', z(ne+1:ne+nm)));
  if any (me > 0)
    fe = gfst_fe_mass (fe, d.xy_exc, me);
  end
  if any (mm > 0)
    fe = gfst_fe_mass (fe, d.xy_meas, mm);
  end
  if isfield (pert, 'clamp')
    kc = 10 ^ draw ('clamp', z(end));
    fx = reshape (fe.fixed, fe.ndof_node, []);
    nodes = find (any (fx, 1));
    fx(2:end, nodes) = false;           % rotations freed, held by springs
    fe.fixed = fx(:);
    for dir = 2:fe.ndof_node
      fe = gfst_fe_spring (fe, nodes, dir, kc);
    end
  end
  [M, K] = gfst_fe_matrices (fe);
  K = K * (1 + draw ('stiffness', z(end - 1)));
  mdl = gfst_modal (M, K, d.nmodes, d.zeta);
  W = gfst_fe_interp (fe, mdl.Phi, [d.xy_meas; d.xy_exc; d.xy_cp; d.xy_lp]);
  w = W(1:3:end, :);
  wx = W(2:3:end, :);
  ncp = size (d.xy_cp, 1);
  pm = w(1:nm, :);
  pe = w(nm+1:nm+ne, :);
  pc = w(nm+ne+1:nm+ne+ncp, :);
  pcx = wx(nm+ne+1:nm+ne+ncp, :);
  pl = w(nm+ne+ncp+1:end, :);
  nk = numel (d.k);
  Qhh = zeros (d.nmodes, d.nmodes, nk);
  Qc = Qhh;
  for j = 1:nk
    Qhh(:, :, j) = pl.' * d.T(:, :, j) * (pcx + 1i * d.k(j) / d.b * pc);
    Qc(:, :, j) = pe.' * d.Qem(:, :, j) * pm;
  end
  pk0 = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, d.k, Qhh, d.V, d.rho, d.b);
  pk = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, d.k, Qc, d.V, d.rho, d.b);
  r = struct ('err', pk.Vf / pk0.Vf - 1, 'Vf', pk.Vf, 'Vf_plant', pk0.Vf, 'f1', mdl.freq_hz(1));
end

function blocks = sample_blocks (samples, nb)
% the samples in nb consecutive blocks
  edges = round (linspace (0, numel (samples), nb + 1));
  blocks = arrayfun (@(b) samples(edges(b)+1:edges(b+1)), 1:nb, 'UniformOutput', false);
end

function v = pick (pert, f, z)
  if isfield (pert, f)
    p = pert.(f);
    v = p(1) + p(2) * z;
  else
    v = zeros (size (z));
  end
end

function q = quantile_hi (a, p)
% the p-quantile (linear between order statistics, as quantile's method 5)
  if isempty (a)
    q = NaN;
    return;
  end
  a = sort (a(:));
  n = numel (a);
  t = n * p + 0.5;
  lo = min (max (floor (t), 1), n);
  hi = min (lo + 1, n);
  q = a(lo) + (t - floor (t)) * (a(hi) - a(lo)) * (t >= 1 && t <= n);
end

function d = check_design (fn, d)
  if ~isstruct (d) || ~isscalar (d)
    error ('gfst:badType', '%s: design must be a struct (fe, xy_meas, xy_exc, Qem, k, b, aero, V, rho)', fn);
  end
  need = {'fe', 'xy_meas', 'xy_exc', 'Qem', 'k', 'b', 'aero', 'V', 'rho'};
  for f = need
    if ~isfield (d, f{1})
      error ('gfst:badValue', '%s: design has no field ''%s''', fn, f{1});
    end
  end
  def = struct ('mach', 0, 'sym', 'none', 'nmodes', 8, 'zeta', 0.01);
  for f = fieldnames (def)'
    if ~isfield (d, f{1}) || isempty (d.(f{1}))
      d.(f{1}) = def.(f{1});
    end
  end
  d.fe = gfst_validate_fe (fn, 'design.fe', d.fe);
  if d.fe.kind_code ~= 1
    error ('gfst:unsupported', '%s: design.fe must be a plate model (gfst_fe_plate)', fn);
  end
  for f = {'xy_meas', 'xy_exc'}
    gfst_check (fn, ['design.' f{1}], d.(f{1}), 'real', 'finite', 'nonempty', 'size', [NaN 2]);
  end
  ne = size (d.xy_exc, 1);
  nm = size (d.xy_meas, 1);
  gfst_check (fn, 'design.k', d.k, 'real', 'finite', 'vector', 'nonnegative');
  d.k = d.k(:)';
  gfst_check (fn, 'design.Qem', d.Qem, 'numeric', 'finite', 'size', [ne nm numel(d.k)]);
  gfst_check (fn, 'design.b', d.b, 'real', 'finite', 'scalar', 'positive');
  if d.b > 1e3   % a semichord above 1 km: a unit mistake (m)
    error ('gfst:outOfRange', '%s: design.b (%g m) must not exceed 1000 m', fn, d.b);
  end
  gfst_check (fn, 'design.rho', d.rho, 'real', 'finite', 'scalar', 'positive');
  if d.rho > 1e3   % a fluid denser than water: a unit mistake (kg/m^3, air 1.225)
    error ('gfst:outOfRange', '%s: design.rho (%g kg/m^3) must not exceed 1000 kg/m^3 (air: 1.225)', fn, d.rho);
  end
  gfst_check (fn, 'design.V', d.V, 'real', 'finite', 'vector', 'positive');
  gfst_check (fn, 'design.nmodes', d.nmodes, 'real', 'scalar', 'integer', 'positive');
  d.aero = gfst_validate_aero (fn, 'design.aero', d.aero);
  d.xy_cp = d.aero.control_points(:, 1:2);
  d.xy_lp = d.aero.load_points(:, 1:2);
  if ~isfield (d, 'T') || isempty (d.T)
    % diag (area) A_j: box forces / q from normalwash / V (gfst_dlm)
    d.T = gfst_dlm (d.aero, d.mach, d.k, d.b, 'sym', d.sym) .* d.aero.area(:);
  end
end

function p = check_pert (fn, p)
  if isempty (p)
    p = struct ();
  end
  if ~isstruct (p) || ~isscalar (p)
    error ('gfst:badType', '%s: pert must be a struct', fn);
  end
  for f = fieldnames (p)'
    if ~any (strcmp (f{1}, {'mass_exc', 'mass_meas', 'stiffness', 'clamp'}))
      error ('gfst:badValue', '%s: pert has an unknown field ''%s'' (mass_exc, mass_meas, stiffness, clamp)', fn, f{1});
    end
    gfst_check (fn, ['pert.' f{1}], p.(f{1}), 'real', 'finite', 'numel', 2);
    if p.(f{1})(2) < 0
      error ('gfst:badValue', '%s: pert.%s(2) (the standard deviation) must not be negative', fn, f{1});
    end
  end
end

%!shared design
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 4, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! k = [0 0.05 0.1 0.2 0.35 0.5 0.75 1 1.5 2];
%! xm = [0.3 0.2; 0.9 0.15; 0.6 0.3; 0.95 0.45; 0.65 0.45];
%! xe = [0.5 0.15; 0.9 0.3; 0.7 0.45; 0.6 0.25];
%! Qem = gfst_condensed_aero (aero, 0, k, 0.375, xm, xe, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'sym', 'symmetric');
%! design = struct ('fe', fe, 'xy_meas', xm, 'xy_exc', xe, 'Qem', Qem, 'k', k, 'b', 0.375, 'aero', aero, ...
%!                  'V', 50:5:900, 'rho', 1.225, 'sym', 'symmetric', 'nmodes', 4);

%!test
%! % no perturbation: the modal condensation of the same 4 modes is exact (err ~ 0)
%! r = gfst_model_error (design, struct (), 2, 1, 'parallel', false);
%! assert (abs (r.err) < 1e-9);
%! assert (abs (r.nominal) < 1e-9);
%! assert (r.f1_ratio, [1; 1]);
%! % added shaker masses: the plant flutters elsewhere and the design's condensation misses
%! % it; its f1 falls; the samples are reproducible one by one
%! p = struct ('mass_exc', [0.1 0.02], 'stiffness', [0 0.02]);
%! r = gfst_model_error (design, p, 4, 7, 'parallel', false);
%! assert (all (r.f1_ratio < 1));
%! assert (all (abs (r.err) > 1e-4));
%! assert (numel (unique (r.err)), 4);
%! r3 = gfst_model_error (design, p, 4, 7, 'samples', 3, 'nominal', false);
%! assert (r3.err, r.err(3));
%! assert (r.median, median (abs (r.err)), 1e-15);
%! % an independent plant for sample 1: its draws by hand
%! randn ('state', [7; 1]);
%! z = randn (11, 1);
%! fe = gfst_fe_mass (design.fe, design.xy_exc, 0.1 + 0.02 * z(1:4));
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K * (1 + 0.02 * z(10)), 4, 0.01);
%! assert (r.f1_ratio(1), mdl.freq_hz(1) / gfst_modal (gfst_fe_matrices (design.fe), ...
%!         nthargout (2, @gfst_fe_matrices, design.fe), 1, 0.01).freq_hz(1), 1e-10);
%! Q = gfst_gaf (design.aero, 0, design.k, 0.375, [], mdl.Phi, 'fe', fe, 'sym', 'symmetric');
%! pk = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, design.k, Q, design.V, 1.225, 0.375);
%! assert (r.Vf_plant(1), pk.Vf, 1e-8 * pk.Vf);

%!test
%! % progress: the line ends at "samples n/n (100%)" serially and in parallel; off is silent
%! p = struct ('mass_meas', [0.02 0.005], 'clamp', [5 0.5]);
%! out = evalc ('r = gfst_model_error (design, p, 3, 2, ''parallel'', false, ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_model_error: samples 3/3 (100%), done in')));
%! out = evalc ('r = gfst_model_error (design, p, 3, 2, ''parallel'', false, ''progress'', false);');
%! assert (out, '');
%! % the same numbers through parcellfun (when the parallel package is installed)
%! if ~isempty (pkg ('list', 'parallel'))
%!   p = struct ('mass_meas', [0.02 0.005], 'clamp', [5 0.5]);
%!   r1 = gfst_model_error (design, p, 3, 2, 'parallel', false);
%!   r2 = gfst_model_error (design, p, 3, 2, 'parallel', true, 'nproc', 2);
%!   assert (r2.parallel);
%!   assert (r2.err, r1.err);
%!   assert (r2.Vf_plant, r1.Vf_plant);
%!   out = evalc ('r = gfst_model_error (design, p, 3, 2, ''parallel'', true, ''nproc'', 2, ''progress'', true);');
%!   assert (~isempty (strfind (out, 'gfst_model_error: samples 3/3 (100%), done in')));
%!   assert (r.err, r1.err);
%! end

%!error <design has no field 'Qem'> gfst_model_error (rmfield (design, 'Qem'), struct (), 1, 1)
%!error <pert has an unknown field> gfst_model_error (design, struct ('mass', [1 1]), 1, 1)
%!error <standard deviation> gfst_model_error (design, struct ('mass_exc', [1 -1]), 1, 1)
%!error <samples must lie in> gfst_model_error (design, struct (), 2, 1, 'samples', 3)
%!error <design.Qem must be> gfst_model_error (setfield (design, 'Qem', 1), struct (), 1, 1)
%!error <design.rho \(1e\+09 kg/m\^3\) must not exceed> gfst_model_error (setfield (design, 'rho', 1e9), struct (), 1, 1)
%!error <cluster must be the connections of pconnect> gfst_model_error (design, struct (), 1, 1, 'cluster', 2)
%!error <design.b \(1e\+09 m\) must not exceed> gfst_model_error (setfield (design, 'b', 1e9), struct (), 1, 1)
