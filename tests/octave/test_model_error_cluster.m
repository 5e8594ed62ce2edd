function test_model_error_cluster ()
% gfst_model_error 'cluster' (issue 20): the Monte Carlo through the parallel package's
% cluster functions (pserver, pconnect, netcellfun) with two servers on this machine gives
% the numbers of the serial run.  pconnect wants distinct host names; 'localhost' and
% '127.0.0.2' (another loopback address) reach the same pserver daemon as two servers,
% each a server process of its own.  The daemon runs without TLS for the test only (its
% ports are open for the few seconds of the test) and, as pserver refuses to run as root,
% as the user nobody when the test runs as root (then on a copy of octave/ that nobody can
% read, as the tree may sit in a private folder).  Skipped, saying why, without the
% parallel package or when a pserver already runs here.
end

%!test
%! if isempty (pkg ('list', 'parallel'))
%!   fprintf ('test_model_error_cluster: skipped: the parallel package (Debian octave-parallel) is not installed\n');
%! else
%!   pkg ('load', 'parallel');
%!   [~, host] = system ('hostname');
%!   pidfile = sprintf ('/tmp/.octave-%s.pid', strtrim (host));
%!   bin = fullfile (fileparts (which ('pserver')), 'bin', 'octave-pserver');
%!   if ~exist (bin, 'file')
%!     bin = '/usr/libexec/octave-pserver';
%!   end
%!   for t = 1:50   % a daemon stopped just before removes its pid file late
%!     if ~exist (pidfile, 'file')
%!       break;
%!     end
%!     pause (0.1);
%!   end
%!   lock = '/tmp/gfst-test-pserver.lock';   % one such test at a time on this machine
%!   [lock_ok, msg] = mkdir (lock);
%!   lock_ok = lock_ok && isempty (msg);        % mkdir says 'directory exists' otherwise
%!   if ~lock_ok || exist (pidfile, 'file')
%!     if lock_ok
%!       rmdir (lock);
%!     end
%!     fprintf ('test_model_error_cluster: skipped: a pserver runs already (%s)\n', pidfile);
%!   elseif ~exist (bin, 'file')
%!     rmdir (lock);
%!     fprintf ('test_model_error_cluster: skipped: no octave-pserver found\n');
%!   else
%!     fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%!     [M, K] = gfst_fe_matrices (fe);
%!     mdl = gfst_modal (M, K, 4, 0.01);
%!     aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%!     k = [0 0.05 0.1 0.2 0.35 0.5 0.75 1 1.5 2];
%!     xm = [0.3 0.2; 0.9 0.15; 0.6 0.3; 0.95 0.45; 0.65 0.45];
%!     xe = [0.5 0.15; 0.9 0.3; 0.7 0.45; 0.6 0.25];
%!     Qem = gfst_condensed_aero (aero, 0, k, 0.375, xm, xe, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'sym', 'symmetric');
%!     design = struct ('fe', fe, 'xy_meas', xm, 'xy_exc', xe, 'Qem', Qem, 'k', k, 'b', 0.375, 'aero', aero, ...
%!                      'V', 50:5:900, 'rho', 1.225, 'sym', 'symmetric', 'nmodes', 4);
%!     p = struct ('mass_exc', [0.1 0.02], 'stiffness', [0 0.02]);
%!     r0 = gfst_model_error (design, p, 5, 3, 'parallel', false);
%!     home = tempname ();
%!     mkdir (home);
%!     cmd = sprintf ('''%s'' --octave-binary ''%s'' --no-auth', bin, fullfile (OCTAVE_HOME (), 'bin', 'octave-cli'));
%!     copy = '';
%!     if getuid () == 0
%!       system (sprintf ('chmod 777 %s', home));
%!       cmd = ['setpriv --reuid=65534 --regid=65534 --clear-groups ' cmd];
%!       % the servers run as nobody, who may not read this tree (a clone in a mode-700
%!       % folder): they, and this client, use a readable copy of octave/
%!       copy = fullfile (home, 'octave');
%!       copyfile (fileparts (which ('gfst_model_error')), copy);
%!       system (sprintf ('chmod -R a+rX %s', copy));
%!       addpath (copy);
%!     end
%!     conn = [];
%!     pid = [];
%!     unwind_protect
%!       % the daemon forks; it does not reuse its ports while connections of a run just
%!       % before are in TIME_WAIT (bind: Address already in use): then try again
%!       t0 = tic;
%!       while isempty (pid) && toc (t0) < 90
%!         [st, ~] = system (sprintf ('cd %s && HOME=%s %s', home, home, cmd));
%!         assert (st, 0);
%!         for t = 1:20
%!           pause (0.1);
%!           if exist (pidfile, 'file')
%!             pid = str2double (fileread (pidfile));
%!             break;
%!           end
%!         end
%!         pause (0.5);
%!         if ~isempty (pid) && kill (pid, 0) ~= 0   % it died on the bind
%!           pid = [];
%!         end
%!         if isempty (pid)
%!           pause (2);
%!         end
%!       end
%!       assert (isscalar (pid) && isfinite (pid), 'no pserver started in 90 s');
%!       conn = pconnect ({'localhost', '127.0.0.2'}, struct ('use_tls', false));
%!       network_set (conn, 'nlocaljobs', 1);
%!       r = gfst_model_error (design, p, 5, 3, 'cluster', conn);
%!       assert (r.cluster, 3);
%!       assert (r.err, r0.err);
%!       assert (r.Vf_plant, r0.Vf_plant);
%!       assert (r.nominal, r0.nominal);
%!       % the two servers are two processes
%!       pids = netcellfun (conn, @(i) getpid (), {1, 2}, 'UniformOutput', false, 'ChunkSize', 1);
%!       assert (numel (unique ([pids{:}])), 2);
%!     unwind_protect_cleanup
%!       if ~isempty (conn)
%!         sclose (conn);
%!       end
%!       if isscalar (pid) && isfinite (pid)
%!         kill (pid, 15);   % the daemon started above, by its pid
%!       end
%!       if ~isempty (copy)
%!         rmpath (copy);
%!       end
%!       confirm_recursive_rmdir (false, 'local');
%!       rmdir (home, 's');
%!       rmdir (lock);
%!     end_unwind_protect
%!   end
%! end
