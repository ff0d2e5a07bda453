function R = xyz_rotation(a)
  % R = Rx(a(1)) Ry(a(2)) Rz(a(3)): SpaceDyn's link orientation rpy2dc(a)'
  % (its X-Y-Z angles, intrinsic), a rotation matrix (columns the rotated axes).
  ca = cos(a); sa = sin(a);
  Rx = [1 0 0; 0 ca(1) -sa(1); 0 sa(1) ca(1)];
  Ry = [ca(2) 0 sa(2); 0 1 0; -sa(2) 0 ca(2)];
  Rz = [ca(3) -sa(3) 0; sa(3) ca(3) 0; 0 0 1];
  R = Rx * Ry * Rz;
end
