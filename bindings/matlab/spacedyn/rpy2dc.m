function C = rpy2dc(roll, pitch, yaw)
  % rpy2dc  SpaceDyn's direction-cosine matrix of X-Y-Z angles:
  % rpy2dc(a)' = Rx(a(1)) Ry(a(2)) Rz(a(3)) (a rotation matrix), so C maps
  % inertial coordinates into the rotated frame. rpy2dc(a) or
  % rpy2dc(roll, pitch, yaw). SpaceDyn's A0 = rpy2dc(Q0)'; URDF's rpy is
  % another convention (docs/MIGRATION.md).
  if nargin == 1
    a = roll(:);
  else
    a = [roll; pitch; yaw];
  end
  ca = cos(a); sa = sin(a);
  Rx = [1 0 0; 0 ca(1) -sa(1); 0 sa(1) ca(1)];
  Ry = [ca(2) 0 sa(2); 0 1 0; -sa(2) 0 ca(2)];
  Rz = [ca(3) -sa(3) 0; sa(3) ca(3) 0; 0 0 1];
  C = (Rx * Ry * Rz)';
end
