% -*- texinfo -*-
% @deftypefn  {} {@var{ds} =} gfst_uff_read (@var{file})
% @deftypefnx {} {@var{ds} =} gfst_uff_read (@var{file}, 'strict', @var{tf})
% Read a universal file (UFF) as written by LMS Test.Lab, I-DEAS, NX, pyuff and
% other test and analysis systems.
%
% @var{ds} is a 1 x n cell array, one struct per dataset in file order (a cell
% array because datasets of different types have different fields).  Every struct
% has the field @code{type}, the dataset number.  Datasets read:
% @table @asis
% @item 58, 58b (function at a DOF: time record, FRF, spectrum)
% @code{binary} (1 for 58b), @code{byte_order} (1 little, 2 big endian; 0 for
% ASCII), @code{id1} ... @code{id5}, @code{func_type}, @code{func_id},
% @code{ver_num}, @code{load_case_id}, @code{rsp_ent_name}, @code{rsp_node},
% @code{rsp_dir}, @code{ref_ent_name}, @code{ref_node}, @code{ref_dir},
% @code{ord_data_type} (2 real single, 4 real double, 5 complex single, 6 complex
% double), @code{num_pts}, @code{abscissa_spacing} (1 even, 0 uneven),
% @code{abscissa_min}, @code{abscissa_inc}, @code{z_axis_value}, for each of the
% prefixes @code{abscissa_}, @code{ordinate_}, @code{orddenom_}, @code{z_axis_}:
% @code{spec_data_type}, @code{len_unit_exp}, @code{force_unit_exp},
% @code{temp_unit_exp}, @code{axis_lab}, @code{axis_units_lab}; then @code{x}
% (abscissa column, computed when even) and @code{data} (column, complex for
% types 5 and 6).  Single-precision data are the nearest single values, held as
% double.
% @item 55 (data at nodes: mode shapes)
% @code{id1} ... @code{id5}, @code{model_type}, @code{analysis_type},
% @code{data_ch}, @code{spec_data_type}, @code{data_type} (2 real, 5 complex),
% @code{n_data_per_node}, @code{int_values} and @code{real_values} (records 7
% and 8), for normal modes (analysis type 2) also @code{load_case}, @code{mode_n},
% @code{freq}, @code{modal_m}, @code{modal_damp_vis}, @code{modal_damp_his}, for
% complex modes (3) @code{load_case}, @code{mode_n}, @code{eig}, @code{modal_a},
% @code{modal_b}; @code{node_nums} (column) and @code{values} (one row per node).
% @item 15, 2411 (nodes)
% @code{node_nums}, @code{def_cs}, @code{disp_cs}, @code{color}, @code{x},
% @code{y}, @code{z} (columns).
% @item 164 (units)
% @code{units_code}, @code{units_description}, @code{temp_mode}, @code{length},
% @code{force}, @code{temp}, @code{temp_offset}.
% @item any other ASCII dataset
% @code{lines}: its text lines (cell column), written back verbatim by
% @code{gfst_uff_write}.  Other binary datasets are skipped by their byte count.
% @end table
%
% The reader tolerates what exporters write: CR LF line ends, a stray line end
% before a binary dataset's closing -1, Fortran @code{D} exponents, numbers whose
% columns touch or shift, short last lines, non-ASCII text.  A dataset 58 whose
% data stop (at its -1) before @code{num_pts} values is kept with the points it
% has and a warning @code{gfst:shortData}; with @code{'strict', true} that is an
% error.  Malformed or truncated files raise @code{gfst:parse} naming the file and
% line; a missing file @code{gfst:io}.
%
% Example:
% @example
% ds = gfst_uff_read ('frf.uff');
% h = ds@{1@};
% plot (h.x, abs (h.data));
% @end example
% @seealso{gfst_uff_write}
% @end deftypefn

function ds = gfst_uff_read (file, varargin)
  fn = 'gfst_uff_read';
  if nargin < 1 || mod (nargin, 2) ~= 1
    gfst_usage ('gfst_uff_read');
  end
  gfst_check (fn, 'file', file, 'string', 'nonempty');
  o = gfst_opts (fn, struct ('strict', false), varargin);
  gfst_check (fn, 'strict', o.strict, 'logical');
  [ds, warns] = gfst_uff_read_mex (file, double (logical (o.strict)));
  for i = 1:numel (warns)
    warning ('gfst:shortData', '%s: %s', fn, warns{i});
  end
end

%!shared d
%! d = fullfile (fileparts (which ('gfst_uff_read')), '..', 'tests', 'data', 'uff');
%! if ~exist (d, 'dir')
%!   d = fullfile (fileparts (which ('gfst_uff_read')), 'testdata', 'uff');   % installed package
%! end

%!test
%! % LMS-style ASCII time record: header fields and values read from the file text
%! ds = gfst_uff_read (fullfile (d, 'dataset58_ascii_time.uff'));
%! assert (iscell (ds) && numel (ds) == 1);
%! h = ds{1};
%! assert (h.type, 58);
%! assert (h.binary, 0);
%! assert (h.id1, 'Mic 01.0Scalar');
%! assert (h.id3, '18-Apr-16 13:49:58');
%! assert ([h.func_type h.rsp_dir h.ord_data_type h.num_pts h.abscissa_spacing], [1 1 2 79292 1]);
%! assert (h.rsp_ent_name, 'Mic 01');
%! assert (h.abscissa_inc, 1.52588e-05);
%! assert (h.abscissa_axis_lab, 'time');
%! assert (h.ordinate_axis_units_lab, 'Pa');
%! assert (h.ordinate_spec_data_type, 21);
%! assert (size (h.data), [79292 1]);
%! assert (h.data([1 7 end]), double (single ([-1.47553E-02; -1.44522E-02; -4.31469E-03])));
%! assert (h.x(end), 79291 * 1.52588e-05, 0);

%!test
%! % the binary twin agrees to the 6 digits the ASCII file keeps
%! tmp = gfst_uff_read (fullfile (d, 'dataset58_ascii_time.uff'));
%! a = tmp{1};
%! tmp = gfst_uff_read (fullfile (d, 'dataset58b_binary_single.uff'));
%! b = tmp{1};
%! assert ([b.binary b.byte_order], [1 1]);
%! assert (b.x, a.x);
%! rel = abs (b.data - a.data) ./ max (abs (b.data), 1e-4);
%! assert (max (rel) < 5.1e-6);
%! a.binary = 1; a.byte_order = 1; a.data = b.data;
%! assert (isequal (a, b));

%!test
%! % binary double: a unit 5 Hz sine at 100 Hz (evaluated in single precision by its writer)
%! tmp = gfst_uff_read (fullfile (d, 'dataset58b_binary_double.uff'));
%! h = tmp{1};
%! assert ([h.ord_data_type h.num_pts h.binary], [4 250 1]);
%! assert (h.rsp_ent_name, ' sine 5 Hz');
%! assert (h.ordinate_axis_lab, 'acc (g)');
%! assert (h.data, sin (2*pi*5*h.x), 1e-5);

%!test
%! % complex single, uneven abscissa (a PSD from a vibration controller)
%! tmp = gfst_uff_read (fullfile (d, 'dataset58_psd_complex_uneven.uff'));
%! h = tmp{1};
%! assert ([h.func_type h.ord_data_type h.abscissa_spacing h.num_pts], [9 5 0 3201]);
%! assert (h.x, (0:3200)');
%! assert (h.data(2), double (single (1.255863E-06)));
%! assert (h.data(5), double (single (4.730446E-05)));
%! assert (h.ordinate_axis_lab, ['g' char(178) '/Hz']);   % Latin-1

%!test
%! % Latin-1 text in the header; complex FRF values
%! tmp = gfst_uff_read (fullfile (d, 'dataset58_non_ascii_header.uff'));
%! h = tmp{1};
%! assert (h.ordinate_axis_units_lab, ['(1/N)*(m/s' char(178) ')']);
%! assert (h.id5, 'H1 : #  2 / #  1');
%! assert (h.data(2), double (single (-5.99924e-02)) + 1i * double (single (-5.53260e-02)));
%! assert (h.data(6), double (single (3.75037)) + 1i * double (single (2.93363)));

%!test
%! % a last data line with fewer columns
%! tmp = gfst_uff_read (fullfile (d, 'dataset58_short_last_line.uff'));
%! h = tmp{1};
%! assert (h.num_pts, 13);
%! assert (h.data(end), double (single (-5.84096)));
%! assert (h.ordinate_axis_units_lab, ['m/s' char([194 178])]);

%!test
%! % normal modes (dataset 55): frequencies and mode shape values from the file
%! ds = gfst_uff_read (fullfile (d, 'dataset55_translation.uff'));
%! assert (numel (ds), 3);
%! assert (cellfun (@(s) s.freq, ds), [10 12 13]);
%! assert (cellfun (@(s) s.mode_n, ds), [1 2 3]);
%! m = ds{2};
%! assert ([m.analysis_type m.data_type m.n_data_per_node], [2 2 3]);
%! assert (m.node_nums, (1:4)');
%! assert (m.values(4, :), [1.98289 1.98289 1.98289]);
%! assert (ds{1}.values(1, 1), -1.46518);

%!test
%! % complex modes with glued columns (4.111111E+03-3.111111E+03)
%! tmp = gfst_uff_read (fullfile (d, 'dataset55_record10.uff'));
%! m = tmp{1};
%! assert (m.analysis_type, 3);
%! assert (m.eig, -1.111111E-01 + 4.111111E+01i);
%! assert (m.modal_a, 4.111111E+03 - 3.111111E+03i);
%! assert (m.modal_b, -1.111110E+05 - 2.111110E+05i);
%! assert (m.node_nums, [111111; 60101]);
%! assert (m.values(1, :), [0, 1.111111E-01 + 9.111111E-02i, 7.111111E-03 + 4.111111E-03i]);
%! tmp = gfst_uff_read (fullfile (d, 'dataset55_translation_rotation.uff'));
%! m6 = tmp{1};
%! assert (size (m6.values), [43 6]);
%! assert (m6.values(16, 1), -1);

%!test
%! % a Test.Lab export: unknown datasets kept raw, units with D exponents, nodes
%! ds = gfst_uff_read (fullfile (d, 'testlab_151_164_18_15_82.uff'));
%! assert (cellfun (@(s) s.type, ds), [151 164 18 15 82 82 82]);
%! assert (ds{1}.lines{1}, 'AME_Test');
%! u = ds{2};
%! assert (u.units_description, 'USER_DEFINED');
%! assert ([u.units_code u.length u.force u.temp], [9 1 1 1]);
%! assert (u.temp_offset, -273.15, 1e-12);
%! n = ds{4};
%! assert (numel (n.node_nums), 36);
%! assert ([n.x(1) n.y(1) n.z(1)], [-2.4 -0.95 0]);
%! assert ([n.x(36) n.y(36) n.z(36)], [1.2 8.4 0]);

%!test
%! % a header announcing 2508876 points over 42: kept with a warning, strict refuses
%! f = fullfile (d, 'dataset58_milestone_in_header.uff');
%! ws = warning ('error', 'gfst:shortData');
%! try
%!   gfst_uff_read (f);
%!   id = ''; msg = '';
%! catch err
%!   id = err.identifier; msg = err.message;
%! end
%! warning ('off', 'gfst:shortData');
%! tmp = gfst_uff_read (f);
%! h = tmp{1};
%! warning (ws);
%! assert (id, 'gfst:shortData');
%! assert (~isempty (strfind (msg, '2508876')));
%! assert (h.num_pts, 42);
%! assert (h.ref_node, -1);
%! assert (h.data(end), double (single (5.39653E-03)));
%! try
%!   gfst_uff_read (f, 'strict', true);
%!   error ('not reached');
%! catch err
%!   assert (err.identifier, 'gfst:parse');
%!   assert (~isempty (strfind (err.message, 'dataset58_milestone_in_header.uff:21:')));
%! end

%!test
%! % a truncated file: gfst:parse naming the file and the line
%! txt = fileread (fullfile (d, 'dataset58_non_ascii_header.uff'));
%! f = [tempname() '.uff'];
%! fid = fopen (f, 'w'); fwrite (fid, txt(1:800)); fclose (fid);
%! try
%!   gfst_uff_read (f);
%!   error ('not reached');
%! catch err
%!   assert (err.identifier, 'gfst:parse');
%!   [~, name] = fileparts (f);
%!   assert (~isempty (regexp (err.message, [name '\.uff:1[0-9]: dataset 58'], 'once')));
%! end
%! delete (f);

%!error <wrong number of arguments> gfst_uff_read ()
%!error id=gfst:io gfst_uff_read ('/nonexistent/file.uff')
%!error id=gfst:badType gfst_uff_read (3)
%!error <unknown option> gfst_uff_read ('x.uff', 'bogus', 1)
%!error id=gfst:parse gfst_uff_read (fullfile (fileparts (which ('gfst_uff_read')), 'gfst_uff_read.m'))
%!error <strict must be true or false> gfst_uff_read ('x.uff', 'strict', NaN)
%!error <strict must be true or false> gfst_uff_read ('x.uff', 'strict', {true})
