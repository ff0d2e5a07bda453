function r = check(r, name, ok, detail)
  % Counts a check of the Octave suites (r.passed, r.failed), printing a
  % failure with its detail.
  if ok
    r.passed = r.passed + 1;
  else
    r.failed = r.failed + 1;
    fprintf('FAILED %s: %s\n', name, detail);
  end
end
