function SV = calc_acc(LP, SV)
  % calc_acc  SV.vd, SV.wd (3 x n): each link centroid's classical
  % acceleration and each link's angular acceleration, inertial, from the
  % state and SV.vd0, SV.wd0, SV.qdd (spacearm's forward acceleration pass).
  [SV.vd, SV.wd] = spacearm_mex('sd_acc', LP, SV);
end
