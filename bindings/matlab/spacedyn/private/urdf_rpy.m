function rpy = urdf_rpy(R)
  % URDF's fixed-axis roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll)
  % (docs/CONVENTIONS.md); at pitch = +-pi/2, yaw = 0.
  rpy = zeros(1, 3);
  c2 = hypot(R(1, 1), R(2, 1));
  rpy(2) = atan2(-R(3, 1), c2);
  if c2 > 1e-12
    rpy(1) = atan2(R(3, 2), R(3, 3));
    rpy(3) = atan2(R(2, 1), R(1, 1));
  else
    rpy(1) = atan2(-R(2, 3), R(2, 2));
  end
end
