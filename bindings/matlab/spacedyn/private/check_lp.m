function n = check_lp(LP)
  % Checks a SpaceDyn LP struct (sizes, values, the tree of BB against SS
  % and S0) and returns LP.num_q; a malformed LP is an error
  % `spacearm:error` with a one-line message naming the field.
  if ~isstruct(LP) || numel(LP) ~= 1
    fail('LP must be a SpaceDyn link-parameter struct (1 x 1)');
  end
  need = {'num_q', 'BB', 'SS', 'S0', 'SE', 'J_type', 'c0', 'cc', 'ce', 'Qi', 'Qe', 'm0', 'm', 'inertia0', 'inertia'};
  for k = 1:numel(need)
    if ~isfield(LP, need{k})
      fail('LP has no field `%s` (a SpaceDyn LP struct needs it)', need{k});
    end
  end
  n = LP.num_q;
  if ~isnumeric(n) || ~isscalar(n) || n ~= fix(n) || n < 1
    fail('LP.num_q must be a positive integer (the number of joints)');
  end
  numeric('BB', [1 n]); numeric('SS', [n n]); numeric('S0', [1 n]); numeric('SE', [1 n]);
  numeric('c0', [3 n]); numeric('cc', [3 n n]); numeric('ce', [3 n]); numeric('Qi', [3 n]);
  numeric('Qe', [3 n]); numeric('m0', [1 1]); numeric('m', [1 n]); numeric('inertia0', [3 3]);
  numeric('inertia', [3 3 * n]);
  if ~ischar(LP.J_type) || numel(LP.J_type) ~= n || ~all(LP.J_type == 'R' | LP.J_type == 'P')
    fail('LP.J_type must be %d characters, each ''R'' (revolute) or ''P'' (prismatic)', n);
  end
  BB = LP.BB(:)';
  for i = 1:n
    if BB(i) ~= fix(BB(i)) || BB(i) < 0 || BB(i) >= i
      fail('LP.BB(%d) = %g: each link''s parent must be 0 (the base) or a lower-numbered link', i, BB(i));
    end
  end
  for i = 1:n
    if LP.S0(i) ~= (BB(i) == 0)
      fail('LP.S0(%d) = %g disagrees with LP.BB(%d) = %d', i, LP.S0(i), i, BB(i));
    end
    for j = 1:n
      want = (j == i) * -1 + (j ~= i && BB(j) == i);
      if LP.SS(i, j) ~= want
        fail('LP.SS(%d,%d) = %g disagrees with LP.BB (expected %d)', i, j, LP.SS(i, j), want);
      end
    end
  end
  if ~all(LP.SE == 0 | LP.SE == 1)
    fail('LP.SE must hold 0 or 1 per link (1: the link has an end point)');
  end
  if LP.m0 <= 0 || any(LP.m <= 0)
    fail('LP.m0 and LP.m must be positive masses (kg)');
  end
  if isfield(LP, 'mass') && abs(LP.mass - (LP.m0 + sum(LP.m))) > 1e-9 * LP.mass
    fail('LP.mass = %.17g but LP.m0 + sum(LP.m) = %.17g', LP.mass, LP.m0 + sum(LP.m));
  end
  tensors = [LP.inertia0 LP.inertia];
  for i = 0:n
    I = tensors(:, 3 * i + (1:3));
    if max(max(abs(I - I'))) > 1e-12 * max(1, max(abs(I(:))))
      if i == 0, what = 'LP.inertia0'; else what = sprintf('LP.inertia(:,%d:%d)', 3 * i - 2, 3 * i); end
      fail('%s is not symmetric', what);
    end
  end
  global Ez
  if ~isempty(Ez) && ~isequal(Ez(:), [0; 0; 1])
    fail('Ez = [%s]: spacearm''s SpaceDyn functions take the joint axes along z (Ez = [0;0;1])', num2str(Ez(:)'));
  end

  function numeric(name, sz)
    v = LP.(name);
    shape_ok = numel(v) == prod(sz) && (sz(1) == 1 || size(v, 1) == sz(1));
    if ~isnumeric(v) || ~isreal(v) || ~shape_ok
      fail('LP.%s must be a real %s array (it is %s)', name, strjoin(arrayfun(@num2str, sz, 'UniformOutput', false), ' x '), ...
           strjoin(arrayfun(@num2str, size(v), 'UniformOutput', false), ' x '));
    end
    bad = find(~isfinite(v), 1);
    if ~isempty(bad)
      fail('LP.%s(%d) is %s (every entry must be finite)', name, bad, num2str(v(bad)));
    end
  end
end

function fail(varargin)
  error('spacearm:error', varargin{:});
end
