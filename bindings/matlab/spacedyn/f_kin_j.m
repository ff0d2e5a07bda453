function [POS_j, ORI_j] = f_kin_j(LP, SV, joints)
  % f_kin_j  Positions (3 x k) and orientations (3 x 3k) of the listed
  % joints, inertial (a prismatic joint's point before its slide).
  [POS_j, ORI_j] = spacearm_mex('sd_kin_j', LP, SV, joints);
end
