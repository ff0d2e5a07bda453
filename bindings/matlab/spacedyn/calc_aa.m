function SV = calc_aa(LP, SV)
  % calc_aa  SV.AA = [A_1 ... A_n] (3 x 3n): each link's link-to-inertial
  % rotation, from SV.A0 and SV.q (spacearm's frame poses of `link<i>`).
  [SV.AA, ~] = spacearm_mex('sd_aa_pos', LP, SV);
end
