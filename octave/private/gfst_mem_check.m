function gfst_mem_check (fn, what, nbytes)
% gfst_mem_check (fn, what, nbytes): raise gfst:outOfMemory, saying the size, when a
% request for NBYTES (WHAT, e.g. 'u (1e9 x 2 samples)') cannot fit: more than the
% memory available (MemAvailable of /proc/meminfo) or than the address space left
% under the process limit (ulimit -v, /proc/self/limits).  Called before allocating.
  if ~(nbytes >= 0)
    error ('gfst:outOfMemory', '%s: %s cannot be allocated (size not finite)', fn, what);
  end
  avail = Inf;
  m = read_kb ('/proc/meminfo', 'MemAvailable:');
  if ~isempty (m)
    avail = m * 1024;
  end
  lim = limit_as ();
  if isfinite (lim)
    used = read_kb ('/proc/self/status', 'VmSize:');
    if ~isempty (used)
      avail = min (avail, lim - used * 1024);
    end
  end
  if ~isfinite (avail)
    avail = 2^40;    % no /proc: refuse only what no machine has
  end
  if nbytes > avail
    error ('gfst:outOfMemory', '%s: %s needs %s, more than the %s available', fn, what, ...
           bytes (nbytes), bytes (max (avail, 0)));
  end
end

function v = read_kb (file, key)
  v = [];
  fid = fopen (file, 'r');
  if fid < 0
    return;
  end
  txt = fread (fid, Inf, 'char=>char')';
  fclose (fid);
  t = regexp (txt, [key '\s*(\d+)'], 'tokens', 'once');
  if ~isempty (t)
    v = str2double (t{1});
  end
end

function lim = limit_as ()
  lim = Inf;
  fid = fopen ('/proc/self/limits', 'r');
  if fid < 0
    return;
  end
  txt = fread (fid, Inf, 'char=>char')';
  fclose (fid);
  t = regexp (txt, 'Max address space\s+(\d+)', 'tokens', 'once');
  if ~isempty (t)
    lim = str2double (t{1});
  end
end

function s = bytes (n)
  u = {'B', 'kB', 'MB', 'GB', 'TB', 'PB', 'EB'};
  e = min (max (floor (log10 (max (n, 1)) / 3), 0), numel (u) - 1);
  s = sprintf ('%.3g %s', n / 1000^e, u{e + 1});
end
