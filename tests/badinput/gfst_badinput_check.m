function ok = gfst_badinput_check (stride)
% ok = gfst_badinput_check (stride): run the bad-input matrix (every STRIDE-th case,
% default all) and fail unless every case that is not a clean gfst: error or a finite
% result (other error, silent NaN/Inf, hang, crash) is listed in known.tsv, the
% open defects (function and case label, tab separated).  Prints the table, the new
% defects, and the listed ones that are fixed (to be removed from known.tsv).
  if nargin < 1
    stride = 1;
  end
  here = fileparts (mfilename ('fullpath'));
  gfst_badinput_run ('stride', stride);
  root = fileparts (fileparts (here));
  out = fullfile (root, 'build', 'badinput', 'cases.tsv');
  c = rows_of (out, 6);
  bad = ~ismember (c{3}, {'gfst', 'accepted'});
  got = strcat (c{1}, ':', c{4});
  k = rows_of (fullfile (here, 'known.tsv'), 2);
  known = strcat (k{1}, ':', k{2});
  new = find (bad & ~ismember (got, known));
  fixed = ~bad & ismember (got, known);
  for i = new'
    printf ('NEW   %s %s (%s): %s\n', c{1}{i}, c{4}{i}, c{3}{i}, c{5}{i});
  end
  printf ('%d defects listed in known.tsv are fixed: remove them from it\n', sum (fixed));
  ok = isempty (new);
  printf ('bad-input matrix: %d new defects\n', numel (new));
end

function c = rows_of (file, nf)
% the tab-separated fields of the lines of FILE, lines starting with '%' left out,
% as nf cell columns
  L = strsplit (fileread (file), "\n");
  L = L(~cellfun (@isempty, L) & ~strncmp (L, '%', 1));
  c = repmat ({cell(numel (L), 1)}, 1, nf);
  for i = 1:numel (L)
    f = strsplit (L{i}, "\t");
    f(end+1:nf) = {''};
    for j = 1:nf
      c{j}{i} = f{j};
    end
  end
end
