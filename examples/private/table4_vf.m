function s = table4_vf (res, ref)
% s = table4_vf (res, ref): "V f" of a gfst_loop_flutter result RES for the table, and
% when REF (a result) is given, RES's difference from it in % ("dV dF").  A result
% without flutter says whether the loop is stable or unstable at both ends.
  if isempty (res)
    s = sprintf ('%17s', '-');
    if nargin > 1
      s = [s, sprintf('%18s', '')];
    end
    return;
  end
  if isnan (res.Vf)
    if all (res.growth > 0)
      s = sprintf ('%17s', 'unstable at all V');
    else
      s = sprintf ('%17s', 'stable at all V');
    end
    if nargin > 1
      s = [s, sprintf('%18s', '')];
    end
    return;
  end
  s = sprintf ('%8.2f %8.2f', res.Vf, res.ff);
  if nargin > 1 && ~isempty (ref) && ~isnan (ref.Vf)
    s = [s, sprintf(' %+7.3f%% %+7.3f%%', 100 * (res.Vf / ref.Vf - 1), 100 * (res.ff / ref.ff - 1))];
  elseif nargin > 1
    s = [s, sprintf('%18s', '')];
  end
end
