function S = tilde(v)
  % tilde  The skew matrix of a 3-vector: tilde(a) * b = cross(a, b).
  S = [0 -v(3) v(2); v(3) 0 -v(1); -v(2) v(1) 0];
end
