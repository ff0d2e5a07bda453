function SV = f_dyn(LP, SV)
  % f_dyn  SpaceDyn's forward dynamics: SV.vd0, SV.wd0, SV.qdd for SV.tau,
  % the base force and torque SV.F0, SV.T0 (about R0, inertial), the
  % end-point forces SV.Fe, SV.Te acting on the robot (inertial) and the
  % global Gravity: HH acc = [F0; T0; tau] - c + J_e' [Fe; Te]. spacearm's
  % ABA.
  [SV.vd0, SV.wd0, SV.qdd] = spacearm_mex('sd_fdyn', LP, SV);
end
