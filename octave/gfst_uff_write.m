% -*- texinfo -*-
% @deftypefn  {} {} gfst_uff_write (@var{file}, @var{datasets})
% @deftypefnx {} {} gfst_uff_write (@var{file}, @var{datasets}, 'format', @var{fmt})
% Write datasets to a universal file (UFF).
%
% @var{datasets} is a cell array of structs as @code{gfst_uff_read} returns them
% (a struct array or a single struct is accepted too).  @code{type} selects the
% dataset: 58 (written as 58b when @code{binary} is 1, in @code{byte_order} 1
% little or 2 big endian), 55, 15, 2411, 164, or any other number with
% @code{lines} (written verbatim).  Reading the written file gives back identical
% structs.
%
% Fields left out take defaults, so a new dataset needs little: for 58,
% @code{data} and either @code{abscissa_inc} (even abscissa, from
% @code{abscissa_min}, default 0) or @code{x} (uneven); @code{ord_data_type}
% defaults to 4 (real double) or 6 (complex double), texts to @code{'NONE'},
% numbers to 0.  For 55: @code{node_nums} and @code{values} (one row per node), and
% for normal modes @code{freq} etc.; the named values (@code{load_case},
% @code{mode_n}, @code{freq}, @code{modal_m}, @code{modal_damp_vis},
% @code{modal_damp_his}; for complex modes @code{eig}, @code{modal_a},
% @code{modal_b}) take precedence over @code{int_values} and @code{real_values}.
% For 15 and 2411: @code{node_nums}, @code{x}, @code{y}, @code{z}.
%
% @var{fmt} is @code{'exact'} (default): numbers get enough digits to read back
% exactly (single precision 9 significant digits, double 17) in fields wider than
% the dataset descriptions'; or @code{'standard'}: the descriptions' Fortran
% formats (e.g.@: 6E13.5 for single, 4E20.12 for double data) for readers that cut
% columns, at the cost of digits.  Binary 58b data are always exact.
%
% Example:
% @example
% h.type = 58; h.func_type = 4; h.rsp_node = 3; h.rsp_dir = 3;
% h.abscissa_inc = 0.5; h.data = H(:);       % an FRF, complex double
% gfst_uff_write ('frf.uff', @{h@});
% @end example
% @seealso{gfst_uff_read}
% @end deftypefn

function gfst_uff_write (file, datasets, varargin)
  fn = 'gfst_uff_write';
  if nargin < 2 || mod (nargin, 2) ~= 0
    gfst_usage ('gfst_uff_write');
  end
  gfst_check (fn, 'file', file, 'string', 'nonempty');
  o = gfst_opts (fn, struct ('format', 'exact'), varargin);
  if ~ischar (o.format) || ~any (strcmpi (o.format, {'exact', 'standard'}))
    error ('gfst:badValue', '%s: format must be ''exact'' or ''standard''', fn);
  end
  standard = strcmpi (o.format, 'standard');
  if isstruct (datasets)
    datasets = num2cell (datasets(:)');
  end
  if ~iscell (datasets)
    error ('gfst:badType', '%s: datasets must be a cell array of structs', fn);
  end
  gfst_uff_write_mex (file, datasets(:)', double (standard));
end

%!shared d, tmp
%! d = fullfile (fileparts (which ('gfst_uff_write')), '..', 'tests', 'data', 'uff');
%! if ~exist (d, 'dir')
%!   d = fullfile (fileparts (which ('gfst_uff_write')), 'testdata', 'uff');   % installed package
%! end
%! tmp = [tempname() '.uff'];

%!test
%! % read -> write -> read is exact for every real file, ASCII and as 58b both byte orders
%! files = dir (fullfile (d, '*.uff'));
%! assert (numel (files) >= 11);
%! ws = warning ('off', 'gfst:shortData');   % the milestone file's short record
%! for k = 1:numel (files)
%!   a = gfst_uff_read (fullfile (d, files(k).name));
%!   gfst_uff_write (tmp, a);
%!   b = gfst_uff_read (tmp);
%!   assert (isequal (a, b), files(k).name);
%!   if a{1}.type == 58 && numel (a) == 1
%!     for order = 1:2
%!       a{1}.binary = 1; a{1}.byte_order = order;
%!       gfst_uff_write (tmp, a);
%!       b = gfst_uff_read (tmp);
%!       assert (isequal (a, b));
%!     end
%!   end
%! end
%! warning (ws);
%! delete (tmp);

%!test
%! % a new complex double FRF with uneven abscissa, and a real single record, from scratch
%! f = [0.5; 1.25; pi; 7];
%! H = 1 ./ (1 - (f/3).^2 + 0.1i*f/3);
%! h = struct ('type', 58, 'func_type', 4, 'rsp_node', 12, 'rsp_dir', -3, 'ref_node', 1, ...
%!             'ref_dir', 3, 'x', f, 'data', H, 'ordinate_axis_lab', 'accelerance');
%! t = struct ('type', 58, 'abscissa_inc', 1/2048, 'data', (1:5)'/3, 'ord_data_type', 2);
%! gfst_uff_write (tmp, {h, t});
%! b = gfst_uff_read (tmp);
%! delete (tmp);
%! assert (b{1}.data, H, 0);
%! assert (b{1}.x, f, 0);
%! assert ([b{1}.ord_data_type b{1}.abscissa_spacing b{1}.rsp_node b{1}.rsp_dir], [6 0 12 -3]);
%! assert (b{1}.ordinate_axis_lab, 'accelerance');
%! assert (b{1}.id1, 'NONE');
%! assert (b{2}.data, double (single ((1:5)'/3)), 0);
%! assert (b{2}.x, (0:4)'/2048, 0);

%!test
%! % mode shapes of a 3-DOF chain as dataset 55 (normal modes)
%! mdl = gfst_modal (diag ([2 1 1]), [3 -1 0; -1 2 -1; 0 -1 1] * 100, 3, 0.02);
%! ds = {};
%! for k = 1:3
%!   ds{k} = struct ('type', 55, 'analysis_type', 2, 'mode_n', k, 'freq', mdl.freq_hz(k), ...
%!                   'modal_m', 1, 'modal_damp_vis', mdl.zeta(k), 'node_nums', (1:3)', ...
%!                   'values', [mdl.Phi(:,k), zeros(3, 2)]);
%! end
%! gfst_uff_write (tmp, ds);
%! b = gfst_uff_read (tmp);
%! delete (tmp);
%! assert (cellfun (@(s) s.freq, b), mdl.freq_hz', 0);
%! assert (b{2}.values(:, 1), mdl.Phi(:, 2), 0);
%! assert (b{3}.mode_n, 3);
%! assert (b{1}.modal_damp_vis, 0.02, 0);

%!test
%! % the standard Fortran formats: 6E13.5 columns for single data
%! a = gfst_uff_read (fullfile (d, 'dataset58_short_last_line.uff'));
%! gfst_uff_write (tmp, a, 'format', 'standard');
%! txt = strsplit (fileread (tmp), char (10));
%! assert (txt{14}, sprintf ('%13.5E', a{1}.data(1:6)));
%! b = gfst_uff_read (tmp);
%! assert (isequal (a, b));
%! delete (tmp);

%!error <wrong number of arguments> gfst_uff_write ('x.uff')
%!error <datasets must be a cell array> gfst_uff_write ('x.uff', 3)
%!error <datasets\{1\}.data must be given> gfst_uff_write ('x.uff', {struct('type', 58)})
%!error <ord_data_type must be 2, 4, 5 or 6> gfst_uff_write ('x.uff', struct ('type', 58, 'data', 1, 'abscissa_inc', 1, 'ord_data_type', 3))
%!error <num_pts> gfst_uff_write ('x.uff', struct ('type', 58, 'data', [1; 2], 'abscissa_inc', 1, 'num_pts', 3))
%!error <must be real for ord_data_type 4> gfst_uff_write ('x.uff', struct ('type', 58, 'data', 1i, 'abscissa_inc', 1, 'ord_data_type', 4))
%!error <abscissa_inc must be given> gfst_uff_write ('x.uff', struct ('type', 58, 'data', 1))
%!error <ordinate_axis_lab must have at most 20> gfst_uff_write ([tempname() '.uff'], struct ('type', 58, 'data', 1, 'abscissa_inc', 1, 'ordinate_axis_lab', repmat ('a', 1, 21)))
%!error <values must have n_data_per_node> gfst_uff_write ('x.uff', struct ('type', 55, 'node_nums', 1, 'values', [1 2 3], 'n_data_per_node', 6))
%!error <format must be> gfst_uff_write ('x.uff', {}, 'format', 'fast')
%!error id=gfst:io gfst_uff_write ('/nonexistent/dir/x.uff', {struct('type', 58, 'data', 1, 'abscissa_inc', 1)})
%!error <abscissa_inc must be finite> gfst_uff_write ([tempname() '.uff'], {struct('type', 58, 'data', [1 2], 'abscissa_inc', Inf)})
%!error <abscissa_min must be finite> gfst_uff_write ([tempname() '.uff'], {struct('type', 58, 'data', [1 2], 'abscissa_inc', 1, 'abscissa_min', NaN)})
