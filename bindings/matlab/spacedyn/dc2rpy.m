function rpy = dc2rpy(C)
  % dc2rpy  The X-Y-Z angles (3 x 1) of a direction-cosine matrix, the
  % inverse of rpy2dc: rpy2dc(dc2rpy(C)) = C, rpy(2) in [-pi/2, pi/2]
  % (at +-pi/2, rpy(3) = 0).
  rpy = xyz_angles(C');
end
