function x = gfst_check(fn, name, x, varargin)
% x = gfst_check(fn, name, x, prop, ...): raise a gfst: error naming argument NAME of
% function FN unless X has every listed property.  Integer, single, logical and sparse
% numbers are converted to full double when the caller takes the output x; called
% without an output, integer and single values are refused (gfst:badType), since
% Octave's integer and single arithmetic would not mix with the doubles.  Properties:
%   'numeric' 'real' 'finite' 'nonempty' 'scalar' 'vector' 'square' 'symmetric'
%   'integer' 'positive' 'nonnegative' 'nonsparse' 'string' 'struct'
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
        if ~(isnumeric(x) || islogical(x)) || ~all(isfinite(x(:)))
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
        a = max(abs(x(:)));
        if ~isempty(x) && max(max(abs(x - x.'))) > 1e-10 * a
          fail(fn, 'gfst:notSymmetric', '%s must be symmetric', name);
        end
      case 'integer'
        if ~(isnumeric(x) || islogical(x)) || ~all(x(:) == round(x(:)))
          fail(fn, 'gfst:badValue', '%s must hold integers', name);
        end
      case 'positive'
        if ~(isnumeric(x) || islogical(x)) || ~all(x(:) > 0)
          fail(fn, 'gfst:badValue', '%s must be positive', name);
        end
      case 'nonnegative'
        if ~(isnumeric(x) || islogical(x)) || ~all(x(:) >= 0)
          fail(fn, 'gfst:badValue', '%s must not be negative', name);
        end
      case 'nonsparse'
        if issparse(x)
          fail(fn, 'gfst:badType', '%s must be a full matrix', name);
        end
      case 'string'
        if ~(ischar(x) && (isrow(x) || isempty(x)))
          fail(fn, 'gfst:badType', '%s must be a string', name);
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
        if ~all(x(:) >= r(1) & x(:) <= r(2))
          fail(fn, 'gfst:outOfRange', '%s must lie in [%g, %g]', name, r(1), r(2));
        end
      case 'open01'
        if ~all(x(:) > 0 & x(:) < 1)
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

%!error <f: u must be n x 1 \(a column\) \(it is 1 x 3\)> gfst_check ('f', 'u', [1 2 3], 'size', [NaN 1])
%!error <f: xy must be n x 2 \(2 columns, any number of rows\) \(it is 2 x 5\)> gfst_check ('f', 'xy', ones (2, 5), 'size', [NaN 2])
%!error <f: y must be 4 x n \(4 rows> gfst_check ('f', 'y', ones (3, 5), 'size', [4 NaN])
%!error <f: A must be 2 x 2 \(it is 3 x 3\)> gfst_check ('f', 'A', eye (3), 'size', [2 2])
%!test
%! assert (gfst_check ('f', 'xy', int8 ([1 2; 3 4]), 'size', [NaN 2]), [1 2; 3 4]);
