function SV = f_dyn(LP, SV)
  % f_dyn  SpaceDyn's forward dynamics: SV.vd0, SV.wd0, SV.qdd for SV.tau,
  % the base force and torque SV.F0, SV.T0 (about R0, inertial), the
  % end-point forces SV.Fe, SV.Te acting on the robot (inertial) and the
  % global Gravity: HH acc = [F0; T0; tau] - c + J_e' [Fe; Te]. spacearm's
  % ABA. As SpaceDyn's f_dyn (which calls calc_aa and calc_pos first), it
  % also refreshes SV.AA and SV.RR at the state.
  [SV.vd0, SV.wd0, SV.qdd, SV.AA, SV.RR] = spacearm_mex('sd_fdyn', LP, SV);
end
