function HH = calc_hh(LP, SV)
  % calc_hh  SpaceDyn's inertia matrix HH ((6+n) x (6+n)) for the velocity
  % [v0; w0; qd] (base centroid velocity and angular velocity, inertial):
  % spacearm's H (CRBA) with the base frame at the base centroid.
  HH = spacearm_mex('sd_hh', LP, SV);
end
