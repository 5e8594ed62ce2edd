% Flutter of Hodges and Pierce's pitch-plunge typical section (Introduction to
% Structural Dynamics and Aeroelasticity, sec. 5.5) with Theodorsen aerodynamics:
% the p-k method on the exact forces, rational approximations (Roger and minimum
% state) and the flutter of their state spaces.  Run from examples/:
%   octave-cli --no-history typical_section_flutter.m
% Results are non-dimensional: b = 1, w_theta = 1, rho = 1, so V = U / (b w_theta).
example_path ();   % ../octave, or the installed package

% ---- assumed values (all in one place) --------------------------------------------
a     = -1/5;     % elastic axis, semi-chords behind mid-chord
e     = -1/10;    % centre of mass, semi-chords behind mid-chord
mu    = 20;       % mass ratio m / (pi rho b^2)
r2    = 6/25;     % radius of gyration squared about the elastic axis, / b^2
sigma = 2/5;      % w_h / w_theta
b     = 1;  rho = 1;  w_theta = 1;
k     = [0, logspace(-3, log10 (3), 120)]';   % tabulated reduced frequencies
V     = linspace (0.2, 3, 281);                % velocities U / (b w_theta)
published = [2.184, 0.649];                    % U_F/(b w_theta), w_F/w_theta (Hodges and Pierce)

% ---- structure and aerodynamics ----------------------------------------------------
m  = mu * pi * rho * b^2;
xt = e - a;
Mh = m * [1, xt; xt, r2];                      % dofs [h/b; theta], per unit span / b^2
Kh = m * w_theta^2 * diag ([sigma^2, r2]);
Ch = zeros (2);
Q  = b^2 * gfst_theodorsen (k, a);             % generalised forces = qinf * Q * [h/b; theta]

% ---- p-k on the exact forces -------------------------------------------------------
pk = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, rho, b);

% ---- rational approximations and their state-space flutter --------------------------
cases = {'roger', 2; 'roger', 4; 'ms', 2; 'ms', 4; 'ms', 6};
res = zeros (size (cases, 1), 5);
for i = 1:size (cases, 1)
  rfa = gfst_rfa (k, Q, cases{i,1}, cases{i,2}, 'optimise', true, 'exact_k0', true);
  fl = gfst_flutter_ss (Mh, Ch, Kh, rfa, V, rho, b);
  res(i,:) = [size(rfa.R, 1), rfa.err.total, fl.Vf, 2*pi*fl.ff / w_theta, rfa.rcond];
  if strcmp (cases{i,1}, 'ms') && cases{i,2} == 4
    fl_ms = fl;
  end
end

fprintf ('\nHodges-Pierce typical section: a = %g, e = %g, mu = %g, r^2 = %g, sigma = %g\n', ...
         a, e, mu, r2, sigma);
fprintf ('%-28s %8s %10s %10s %10s\n', 'method', 'states', 'fit error', 'U_F/bw_t', 'w_F/w_t');
fprintf ('%-28s %8s %10s %10.4f %10.4f\n', 'published (p-k and k)', '-', '-', published);
fprintf ('%-28s %8s %10s %10.4f %10.4f\n', 'p-k, exact Theodorsen', '-', '-', pk.Vf, 2*pi*pk.ff / w_theta);
for i = 1:size (cases, 1)
  fprintf ('%-28s %8d %10.2e %10.4f %10.4f\n', sprintf ('state space, %s %d lags', cases{i,:}), ...
           res(i,1), res(i,2), res(i,3), res(i,4));
end
fprintf ('divergence U_D/(b w_theta): %.4f (analytic sqrt(mu r^2 / (2 (a + 1/2))) = %.4f)\n', ...
         pk.divergence.V, sqrt (mu * r2 / (2 * (a + 0.5))));

h = gfst_plot_vg (pk, 'vunit', 'b \omega_\theta');
gfst_save_plot (h, '../out/typical_section_vg_pk.png');
close (h);
h = gfst_plot_vg (fl_ms, 'vunit', 'b \omega_\theta', 'method', 'state space, MS 4 lags');
gfst_save_plot (h, '../out/typical_section_vg_ms4.png');
close (h);
fprintf ('V-g / V-f plots: ../out/typical_section_vg_pk.png, ../out/typical_section_vg_ms4.png\n');
