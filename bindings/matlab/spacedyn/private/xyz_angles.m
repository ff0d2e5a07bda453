function a = xyz_angles(R)
  % The X-Y-Z angles a with R = Rx(a(1)) Ry(a(2)) Rz(a(3)) (SpaceDyn's Qi,
  % Qe): a(2) in [-pi/2, pi/2]; at a(2) = +-pi/2, a(3) = 0.
  a = zeros(3, 1);
  c2 = hypot(R(1, 1), R(1, 2));
  a(2) = atan2(R(1, 3), c2);
  if c2 > 1e-12
    a(1) = atan2(-R(2, 3), R(3, 3));
    a(3) = atan2(-R(1, 2), R(1, 1));
  else
    a(1) = atan2(R(3, 2), R(2, 2));
  end
end
