function [POS_e, ORI_e] = f_kin_e(LP, SV, joints)
  % f_kin_e  Position (3) and orientation (3 x 3, end-point-to-inertial) of
  % the end point of link joints(end), inertial.
  [POS_e, ORI_e] = spacearm_mex('sd_kin_e', LP, SV, joints);
end
