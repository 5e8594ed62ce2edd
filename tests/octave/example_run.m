function example_run (file)
% example_run (file): run the example script FILE in a workspace of its own (run
% executes a script in its caller's workspace, where it would overwrite the caller's
% loop variables), with its printed output captured; the working folder is restored.
  here = pwd ();
  unwind_protect
    evalc (sprintf ('run (''%s'')', file));
  unwind_protect_cleanup
    cd (here);
  end_unwind_protect
end
