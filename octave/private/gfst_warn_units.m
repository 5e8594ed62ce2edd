function gfst_warn_units (fn, what, name, x)
% Warnings for values that are legal but very likely a unit mistake:
%   gfst_warn_units (fn, 'hz', name, f)      f (Hz) that is 2 pi times a round grid: rad/s
%                                            given where Hz is meant (gfst:radPerSecond)
%   gfst_warn_units (fn, 'zeta', name, z)    a damping ratio >= 0.5 (1 meant as 1 %?;
%                                            0.01 is 1 % of critical) (gfst:zetaPercent)
  switch what
    case 'hz'
      f = x(:);
      f = f(f > 0);
      if isempty (f)
        return;
      end
      % round in Hz (multiples of 0.01 Hz) only after dividing by 2 pi: rad/s
      c = f / (2*pi) * 100;
      r = f * 100;
      tol = 1e-8 * max (c);
      if all (abs (c - round (c)) <= tol) && ~all (abs (r - round (r)) <= 1e-8 * max (r))
        warning ('gfst:radPerSecond', ['%s: %s looks like rad/s (2 pi times a grid of round ' ...
                 'frequencies); %s is in Hz'], fn, name, name);
      end
    case 'zeta'
      if any (x(:) >= 0.5)
        warning ('gfst:zetaPercent', ['%s: %s = %g is a fraction of critical damping (0.01 is ' ...
                 '1 %%, 1 is critical); was %g %% meant?'], fn, name, max (x(:)), max (x(:)));
      end
    otherwise
      error ('gfst:internal', 'gfst_warn_units: unknown check ''%s''', what);
  end
end

%!warning <f_hz looks like rad/s> gfst_warn_units ('f', 'hz', 'f_hz', 2*pi*(1:0.1:60))
%!warning <f_hz looks like rad/s> gfst_warn_units ('f', 'hz', 'f_hz', 2*pi*[12.5 31 40])
%!warning <zeta = 1 is a fraction of critical damping> gfst_warn_units ('f', 'zeta', 'zeta', 1)
%!test
%! % Hz grids, with or without a zero, and measured frequencies give no warning
%! lastwarn ('');
%! gfst_warn_units ('f', 'hz', 'f_hz', 1:0.1:60);
%! gfst_warn_units ('f', 'hz', 'f_hz', [0 logspace(0, 2, 50)]);
%! gfst_warn_units ('f', 'hz', 'f_hz', [31.27 52.9 118.34]);
%! gfst_warn_units ('f', 'hz', 'f_hz', linspace (0, 100, 1001));
%! gfst_warn_units ('f', 'zeta', 'zeta', [0.01 0.02 0.3]);
%! assert (lastwarn (), '');
%! % a grid perturbed off the 2 pi multiples by more than rounding does not warn either
%! gfst_warn_units ('f', 'hz', 'f_hz', 2*pi*(1:0.1:60) + 1e-5);
%! assert (lastwarn (), '');
