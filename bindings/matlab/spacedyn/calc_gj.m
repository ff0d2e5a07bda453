function GJ = calc_gj(LP, SV, num_e)
  % calc_gj  The generalized Jacobian (6 x n) of end point num_e,
  % J* = J_m - J_b H_b^-1 H_bm (zero momentum), J_b about R0.
  GJ = spacearm_mex('sd_gj', LP, SV, num_e);
end
