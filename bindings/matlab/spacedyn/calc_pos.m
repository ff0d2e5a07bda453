function SV = calc_pos(LP, SV)
  % calc_pos  SV.RR (3 x n): each link's centroid, inertial, from SV.R0,
  % SV.A0 and SV.q (spacearm's frame poses; RR_i = p_i - A_i cc(:,i,i)).
  [~, SV.RR] = spacearm_mex('sd_aa_pos', LP, SV);
end
