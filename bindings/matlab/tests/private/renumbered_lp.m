function L = renumbered_lp(LP, p)
  % LP with its links renumbered: link k of L is link p(k) of LP (every
  % parent still before its child, as SpaceDyn requires). Written here
  % from SpaceDyn's LP definition, for the tests of LPs whose numbering is
  % not spacearm's depth-first order.
  n = LP.num_q;
  inv(p) = 1:n;
  L = LP;
  for k = 1:n
    b = LP.BB(p(k));
    L.BB(k) = 0;
    if b > 0, L.BB(k) = inv(b); end
  end
  L.SS = LP.SS(p, p); L.S0 = LP.S0(p); L.SE = LP.SE(p); L.J_type = LP.J_type(p);
  L.c0 = LP.c0(:, p); L.cc = LP.cc(:, p, p); L.ce = LP.ce(:, p);
  L.Qi = LP.Qi(:, p); L.Qe = LP.Qe(:, p); L.m = LP.m(p);
  blocks = reshape(1:3 * n, 3, n);
  L.inertia = LP.inertia(:, reshape(blocks(:, p), 1, []));
end
