function J = calc_je(LP, SV, joints)
  % calc_je  The end point's Jacobian (6 x n, rows [linear; angular],
  % inertial) of the end point of link joints(end), with the columns of the
  % listed joints (j_num's list) and zeros elsewhere: spacearm's J_m.
  J = spacearm_mex('sd_je', LP, SV, joints);
end
