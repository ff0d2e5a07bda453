function r = raises(r, name, f, needle)
  % A check that f() raises `spacearm:error` with a one-line message
  % containing `needle`.
  try
    f();
    r = check(r, name, false, 'no error raised');
  catch e
    r = check(r, name, strcmp(e.identifier, 'spacearm:error') && ~isempty(strfind(e.message, needle)) ...
              && isempty(strfind(e.message, char(10))), sprintf('%s: %s', e.identifier, e.message));
  end
end
