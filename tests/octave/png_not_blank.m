function png_not_blank (file)
% png_not_blank (file): FILE exists and is a PNG with a drawing on it: more than 1 % of
% its pixels differ from the most common (background) colour.  gnuplot writes the file
% through its pipe after print returns: on a loaded machine it may take a while, so the
% file is waited for (up to 30 s) until its size stops changing.
  t0 = tic;
  last = -1;
  while toc (t0) < 30
    d = dir (file);
    if ~isempty (d) && d.bytes > 0 && d.bytes == last
      break;
    end
    if ~isempty (d)
      last = d.bytes;
    end
    pause (0.2);
  end
  assert (exist (file, 'file') == 2, sprintf ('no plot %s', file));
  img = double (imread (file));
  px = reshape (img, [], size (img, 3));
  [u, ~, j] = unique (px, 'rows');
  counts = accumarray (j, 1);
  assert (size (u, 1) > 2, sprintf ('%s has %d colours', file, size (u, 1)));
  assert (1 - max (counts) / size (px, 1) > 0.01, sprintf ('%s is blank', file));
end
