function r = near(r, name, got, want, tol)
  % A check that `got` has `want`'s size and equals it within `tol`,
  % relative to max(1, max |want|).
  err = max(abs(got(:) - want(:))) / max(1, max(abs(want(:))));
  r = check(r, name, isequal(size(got), size(want)) && err <= tol, ...
            sprintf('size %s vs %s, relative error %g', mat2str(size(got)), mat2str(size(want)), err));
end
