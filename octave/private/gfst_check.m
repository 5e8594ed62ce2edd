function x = gfst_check(fn, name, x, varargin)
% x = gfst_check(fn, name, x, prop, ...): raise a gfst: error naming argument NAME of
% function FN unless X has every listed property.  Integer, single, logical and sparse
% numbers are converted to full double when the caller takes the output x; called
% without an output, integer and single values are refused (gfst:badType), since
% Octave's integer and single arithmetic would not mix with the doubles.  Properties:
%   'numeric' 'real' 'finite' 'nonempty' 'scalar' 'vector' 'square' 'symmetric'
%   'integer' (finite whole numbers) 'positive' 'nonnegative' 'nonsparse'
%   'string' (a row of characters without NUL) 'struct' 'logical' (a scalar true or
%   false: logical, or real 0 or 1) 'handle' (graphics handles)
%   'size', [r c] (NaN for any)   'numel', n   'range', [lo hi] (inclusive)
%   'open01'  (0 < x < 1)   'increasing' (strictly)
  if nargout > 0 && (isnumeric(x) || islogical(x))
    x = double(full(x));
  elseif (isinteger(x) || isa(x, 'single')) && any(strcmp(varargin, 'real') | strcmp(varargin, 'numeric') ...
                                                   | strcmp(varargin, 'finite'))
    fail(fn, 'gfst:badType', '%s must be double (it is %s: convert it with double())', name, class(x));
  end
  i = 1;
  while i <= numel(varargin)
    p = varargin{i};
    switch p
      case 'numeric'
        if ~(isnumeric(x) || islogical(x))
          fail(fn, 'gfst:badType', '%s must be numeric', name);
        end
      case 'real'
        if ~(isnumeric(x) || islogical(x)) || ~isreal(x)
          fail(fn, 'gfst:badType', '%s must be real numeric', name);
        end
      case 'finite'
        if ~(isnumeric(x) || islogical(x)) || ~allfinite(x)
          fail(fn, 'gfst:notFinite', '%s must be finite (no NaN or Inf)', name);
        end
      case 'nonempty'
        if isempty(x)
          fail(fn, 'gfst:badSize', '%s must not be empty', name);
        end
      case 'scalar'
        if ~isscalar(x)
          fail(fn, 'gfst:badSize', '%s must be a scalar', name);
        end
      case 'vector'
        if ~(isvector(x) || isempty(x))
          fail(fn, 'gfst:badSize', '%s must be a vector', name);
        end
      case 'square'
        if ndims(x) ~= 2 || size(x, 1) ~= size(x, 2)
          fail(fn, 'gfst:badSize', '%s must be a square matrix (it is %s)', name, dimstr(x));
        end
      case 'symmetric'
        if ~isempty(x) && asymmetry(x) > 1e-10 * maxabs(x)
          fail(fn, 'gfst:notSymmetric', '%s must be symmetric', name);
        end
      case 'integer'
        % v - round(v) is NaN for Inf and NaN: one pass tests whole and finite
        if ~(isnumeric(x) || islogical(x)) || ~isreal(x) || ~all(vals(x) - round(vals(x)) == 0)
          fail(fn, 'gfst:badValue', '%s must hold integers', name);
        end
      case 'logical'
        if ~(isscalar(x) && (islogical(x) || (isnumeric(x) && isreal(x) && (x == 0 || x == 1))))
          fail(fn, 'gfst:badValue', '%s must be true or false', name);
        end
      case 'handle'
        if isempty(x) || ~all(ishghandle(x(:)))
          fail(fn, 'gfst:badValue', '%s must be a graphics handle (e.g. from figure or gca)', name);
        end
      case 'positive'
        if ~(isnumeric(x) || islogical(x)) || nnz(x) < numel(x) || ~all(vals(x) > 0)
          fail(fn, 'gfst:badValue', '%s must be positive', name);
        end
      case 'nonnegative'
        if ~(isnumeric(x) || islogical(x)) || ~all(vals(x) >= 0)
          fail(fn, 'gfst:badValue', '%s must not be negative', name);
        end
      case 'nonsparse'
        if issparse(x)
          fail(fn, 'gfst:badType', '%s must be a full matrix', name);
        end
      case 'string'
        if ~(ischar(x) && (isrow(x) || isempty(x)))
          fail(fn, 'gfst:badType', '%s must be a string (a row of characters)', name);
        end
        if any(x == 0)
          fail(fn, 'gfst:badValue', '%s must not contain a NUL character', name);
        end
      case 'struct'
        if ~isstruct(x)
          fail(fn, 'gfst:badType', '%s must be a struct', name);
        end
      case 'size'
        i = i + 1;
        want = varargin{i};
        sz = size(x);
        if numel(sz) ~= numel(want) || any(~isnan(want) & sz ~= want)
          fail(fn, 'gfst:badSize', '%s must be %s (it is %s)', name, sizestr(want), dimstr(x));
        end
      case 'numel'
        i = i + 1;
        if numel(x) ~= varargin{i}
          fail(fn, 'gfst:badSize', '%s must have %d elements (it has %d)', name, varargin{i}, numel(x));
        end
      case 'range'
        i = i + 1;
        r = varargin{i};
        v = vals(x);
        if ~all(v >= r(1) & v <= r(2)) || (numel(v) < numel(x) && ~(0 >= r(1) && 0 <= r(2)))
          fail(fn, 'gfst:outOfRange', '%s must lie in [%g, %g]', name, r(1), r(2));
        end
      case 'open01'
        if nnz(x) < numel(x) || ~all(vals(x) > 0 & vals(x) < 1)
          fail(fn, 'gfst:outOfRange', '%s must lie strictly between 0 and 1', name);
        end
      case 'increasing'
        if any(diff(x(:)) <= 0)
          fail(fn, 'gfst:badValue', '%s must be strictly increasing', name);
        end
      otherwise
        error('gfst:internal', 'gfst_check: unknown property ''%s''', p);
    end
    i = i + 1;
  end
end

% The entries to test: a sparse matrix's nonzeros (its zeros pass every test
% 'finite', 'integer' and 'nonnegative' make; the callers handle them for the
% others), a full one's entries (x(:) shares x's data).
function v = vals(x)
  if issparse(x)
    v = nonzeros(x);
  else
    v = x(:);
  end
end

% all(isfinite(x(:))) without an entry-sized temporary in the common case: a
% finite sum means finite entries (NaN and Inf propagate); an overflowing sum of
% finite entries falls back to the entrywise test.
function ok = allfinite(x)
  if issparse(x)
    ok = isfinite(full(sum(sum(x))));   % column sums: no copy of the nonzeros
  else
    ok = isfinite(sum(x(:)));
  end
  if ~ok
    ok = all(isfinite(vals(x)));
  end
end

% max |x| without a temporary for a full real x (NaN ignored, as max does).
function a = maxabs(x)
  if issparse(x) || ~isreal(x)
    a = max(abs(vals(x)));
  else
    a = max(max(x(:)), -min(x(:)));
  end
end

% max |x - x.'|: sparse directly; full by blocks of 64 columns against the
% matching rows below the diagonal block (no n x n temporaries).
function e = asymmetry(x)
  [n, m] = size(x);
  if n ~= m
    e = inf;
  elseif issparse(x)
    e = full(max([0; abs(nonzeros(x - x.'))]));
  else
    e = 0;
    for j = 1:64:n
      J = j:min(j + 63, n);
      R = j:n;
      e = max(e, max(max(abs(x(R, J) - x(J, R).'))));
    end
  end
end

function fail(fn, id, fmt, varargin)
  error(id, ['%s: ' fmt], fn, varargin{:});
end

function s = sizestr(want)
% [NaN 2] -> 'n x 2 (one row each, 2 columns)'; free sizes are n, m, p
  free = 'nmp';
  c = cell(1, numel(want));
  k = 0;
  for j = 1:numel(want)
    if isnan(want(j))
      k = k + 1;
      c{j} = free(min(k, 3));
    else
      c{j} = sprintf('%d', want(j));
    end
  end
  s = strjoin(c, ' x ');
  if numel(want) == 2 && k == 1
    if isnan(want(1)) && want(2) == 1
      s = [s ' (a column)'];
    elseif isnan(want(2)) && want(1) == 1
      s = [s ' (a row)'];
    elseif isnan(want(1))
      s = sprintf('%s (%d columns, any number of rows)', s, want(2));
    else
      s = sprintf('%s (%d rows, any number of columns)', s, want(1));
    end
  end
end

function s = dimstr(x)
  s = sprintf('%d x ', size(x));
  s = s(1:end-3);
end

%!test
%! assert (gfst_check ('f', 'x', int8 (3), 'integer'), 3);
%! gfst_check ('f', 'flag', true, 'logical');
%! gfst_check ('f', 'flag', 0, 'logical');
%! gfst_check ('f', 's', 'abc', 'string');
%!error <f: n must hold integers> gfst_check ('f', 'n', Inf, 'integer')
%!error <f: n must hold integers> gfst_check ('f', 'n', 2 + 1i, 'integer')
%!error <f: n must hold integers> gfst_check ('f', 'n', {1}, 'integer')
%!error <f: flag must be true or false> gfst_check ('f', 'flag', NaN, 'logical')
%!error <f: flag must be true or false> gfst_check ('f', 'flag', Inf, 'logical')
%!error <f: flag must be true or false> gfst_check ('f', 'flag', 1 + 0.5i, 'logical')
%!error <f: flag must be true or false> gfst_check ('f', 'flag', {true}, 'logical')
%!error <f: flag must be true or false> gfst_check ('f', 'flag', [true true], 'logical')
%!error <f: s must be a string> gfst_check ('f', 's', ['ab'; 'cd'], 'string')
%!error <f: s must not contain a NUL> gfst_check ('f', 's', ['ab' char(0) 'c'], 'string')
%!error <f: h must be a graphics handle> gfst_check ('f', 'h', 99999, 'handle')

%!test
%! % sparse inputs are tested on their nonzeros: the same verdicts as full
%! A = sparse ([4 1 0; 1 3 0; 0 0 2]);
%! gfst_check ('f', 'A', A, 'finite', 'symmetric', 'nonnegative', 'integer', 'range', [0 4]);
%! gfst_check ('f', 'A', full (A), 'finite', 'symmetric', 'nonnegative', 'integer', 'range', [0 4]);
%! gfst_check ('f', 'v', sparse ([0.5 0.25]), 'positive', 'open01');
%! % a finite sum is the fast path; an overflowing one of finite entries is still finite
%! gfst_check ('f', 'x', [1e308 1e308 -1e308], 'finite');
%!error <A must be symmetric> gfst_check ('f', 'A', sparse ([1 2; 2.001 1]), 'symmetric')
%!error <A must be finite> gfst_check ('f', 'A', sparse ([1 0; 0 NaN]), 'finite')
%!error <A must be finite> gfst_check ('f', 'A', [1e308 1e308 Inf], 'finite')
%!error <A must be positive> gfst_check ('f', 'A', speye (2), 'positive')
%!error <A must lie in> gfst_check ('f', 'A', speye (2), 'range', [0.5 2])
%!error <A must lie strictly between 0 and 1> gfst_check ('f', 'A', sparse ([0.5 0]), 'open01')
%!error <A must not be negative> gfst_check ('f', 'A', sparse ([0 -1]), 'nonnegative')
%!error <A must hold integers> gfst_check ('f', 'A', sparse ([0 1.5]), 'integer')
%!test
%! % full 'symmetric' in blocks of 64 columns: a perturbation anywhere is found
%! n = 150;
%! S = rand (n);  S = S + S.';
%! gfst_check ('f', 'S', S, 'symmetric');
%! for ij = [1 2; 3 140; 64 65; 70 150; 149 150].'
%!   T = S;
%!   T(ij(1), ij(2)) = T(ij(1), ij(2)) * (1 + 1e-8);
%!   try
%!     gfst_check ('f', 'T', T, 'symmetric');
%!     error ('missed (%d, %d)', ij);
%!   catch err
%!     assert (err.identifier, 'gfst:notSymmetric');
%!   end
%!   T(ij(1), ij(2)) = S(ij(1), ij(2)) * (1 + 1e-13);   % below the tolerance 1e-10 max |T|
%!   gfst_check ('f', 'T', T, 'symmetric');
%! end
%!error <f: u must be n x 1 \(a column\) \(it is 1 x 3\)> gfst_check ('f', 'u', [1 2 3], 'size', [NaN 1])
%!error <f: xy must be n x 2 \(2 columns, any number of rows\) \(it is 2 x 5\)> gfst_check ('f', 'xy', ones (2, 5), 'size', [NaN 2])
%!error <f: y must be 4 x n \(4 rows> gfst_check ('f', 'y', ones (3, 5), 'size', [4 NaN])
%!error <f: A must be 2 x 2 \(it is 3 x 3\)> gfst_check ('f', 'A', eye (3), 'size', [2 2])
%!test
%! assert (gfst_check ('f', 'xy', int8 ([1 2; 3 4]), 'size', [NaN 2]), [1 2; 3 4]);
