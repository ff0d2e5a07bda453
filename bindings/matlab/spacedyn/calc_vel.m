function SV = calc_vel(LP, SV)
  % calc_vel  SV.vv, SV.ww (3 x n): each link centroid's velocity and each
  % link's angular velocity, inertial, from the state (spacearm's frame
  % Jacobians).
  [SV.vv, SV.ww] = spacearm_mex('sd_vel', LP, SV);
end
