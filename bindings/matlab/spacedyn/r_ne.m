function Force = r_ne(LP, SV)
  % r_ne  SpaceDyn's inverse dynamics: Force = [F0; T0; tau] ((6+n) x 1;
  % F0, T0 on the base, T0 about R0, inertial) for SV.vd0, SV.wd0, SV.qdd,
  % the global Gravity and the end-point loads SV.Fe, SV.Te, which r_ne
  % (as SpaceDyn's) takes as loads the robot exerts: Force = HH acc + c +
  % J_e' [Fe; Te]. spacearm's RNEA.
  Force = spacearm_mex('sd_rne', LP, SV);
end
