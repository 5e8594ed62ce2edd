function t = table4_sampled (sys, meas, rfa, opts, rates, ref, Vb)
% t = table4_sampled (sys, meas, rfa, opts, rates, ref, Vb): the sampled study of
% gfst_table4.m: the ideal loop with its force path sampled at each rate of RATES
% (one-sample compute delay, zero-order hold), for each sensor kind of gfst_loop,
% uncompensated, compensated by its known delay and by the delay measured on a
% virtual multisine test (gfst_loop_delay at 0.9 Vf of REF over 10-60 Hz); each row's
% flutter and its difference from REF (the continuous ideal loop, eig).  Printed;
% returns the time taken (s).  With compensation the ideal sensors use z alone, as
% the displacement sensors do (gfst_loop), so their rows are the displacement rows.
%
% Flutter of a sampled loop here: the zero of the largest real part of its roots
% between 5 Hz and 0.45 fs (gfst_loop_eig: the loop discretised exactly).  Roots
% outside that band are printed when unstable at the flutter speed: the
% uncompensated acceleration-sensed loops have unstable slow real roots.  A row
% unstable at both ends of the bracket prints its largest root at the lower end.
% Compensation beyond its valid range (the highest mode above fs/10, gfst_loop's
% warning gfst:compensationRange) is marked so.
  t0 = tic;
  kinds = {'ideal', 'displacement', 'acceleration'};
  fprintf ('\nForce path sampled at fs (zero-order hold, one-sample compute delay), ideal loop; eig:\n');
  fprintf ('%8s %-13s %-10s %9s %17s %18s  %s\n', 'fs (kHz)', 'sensors', 'compensate', 'tau (ms)', ...
           'V, f', 'vs continuous', 'roots outside 5 Hz - 0.45 fs');
  w = warning ('off', 'gfst:noSignChange');
  fmax = sqrt (max (real (eig (sys.Kq, sys.Mq)))) / (2 * pi);   % the highest mode
  names = {'no', 'known', 'measured'};
  for fs = rates
    rows = cell (3, 3);
    for i = [2 1 3]   % displacement first: compensated, ideal sensors are the same system
      l = gfst_loop (sys, meas, rfa, 'ideal', opts{:}, 'fs', fs, 'sensors', kinds{i});
      if i > 1   % (ideal: the displacement sensors' measured delay, the same system)
        tm = gfst_loop_delay (l, 0.9 * ref.Vf, [10 60]);
      end
      comps = {false, true, tm};
      for j = 1:3
        lc = l;
        lc.compensate = comps{j};
        if ~(i == 1 && j > 1)
          [r, other] = flutter (lc, Vb, [5 0.45 * fs]);
        else
          r = rd{j};  other = od{j};   % the displacement rows
        end
        if i == 2
          rd{j} = r;  od{j} = other;
        end
        taus = [0, gfst_loop_delay(lc), tm];
        tau = taus(j);
        note = '';
        if other > 0
          note = sprintf ('unstable: %+.3g 1/s', other);
        end
        if isnan (r.Vf) && all (r.growth > 0)
          [~, ~, ~, gw] = growth (lc, Vb(1), [5 0.45 * fs]);
          note = sprintf ('at %g m/s: %+.3g 1/s at %.0f Hz', Vb(1), gw(1), gw(2));
        end
        if j > 1 && fmax > fs / 10
          note = [note, sprintf(' (beyond the valid range: mode %.0f Hz > fs/10)', fmax)];
        end
        rows{i, j} = sprintf ('%8g %-13s %-10s %9.4f %s  %s', fs / 1e3, kinds{i}, names{j}, 1e3 * tau, ...
                              table4_vf (r, ref), note);
      end
    end
    rows = rows';
    fprintf ('%s\n', rows{:});
  end
  warning (w);
  t = toc (t0);
end

function [r, other] = flutter (loop, Vb, band)
  g = @(V) growth (loop, V, band);
  r = struct ('Vf', NaN, 'ff', NaN, 'growth', [g(Vb(1)), g(Vb(2))]);
  other = NaN;
  if ~(r.growth(1) < 0 && r.growth(2) > 0)
    return;
  end
  r.Vf = fzero (g, Vb, optimset ('TolX', 1e-2));
  [~, r.ff, other] = growth (loop, r.Vf, band);
end

function [g, f, other, top] = growth (loop, V, band)
  lam = gfst_loop_eig (loop, V);
  lam = lam(~isnan (lam));
  fr = abs (imag (lam)) / (2 * pi);
  in = fr > band(1) & fr < band(2);
  [g, i] = max (real (lam(in)));
  fin = fr(in);
  f = fin(i);
  other = max (real (lam(~in)));
  [~, j] = max (real (lam));
  top = [real(lam(j)), fr(j)];   % the largest root: growth, frequency
end
