function SV = init_SV(LP)
  % init_SV  SpaceDyn's state struct for LP, at rest at the origin:
  % R0 (base centroid, inertial), Q0 (roll-pitch-yaw as SpaceDyn's, A0 =
  % rpy2dc(Q0)'), A0 (base-to-inertial rotation), v0, w0, vd0, wd0
  % (inertial), q, qd, qdd, tau (LP.num_q x 1), F0, T0 (on the base, about
  % R0, inertial), Fe, Te (3 x num_q, on the end points, inertial), AA, RR,
  % vv, ww, vd, wd (per link).
  n = LP.num_q;
  SV.R0 = zeros(3, 1); SV.Q0 = zeros(3, 1); SV.A0 = eye(3);
  SV.AA = zeros(3, 3 * n); SV.RR = zeros(3, n);
  SV.v0 = zeros(3, 1); SV.w0 = zeros(3, 1); SV.vd0 = zeros(3, 1); SV.wd0 = zeros(3, 1);
  SV.q = zeros(n, 1); SV.qd = zeros(n, 1); SV.qdd = zeros(n, 1);
  SV.vv = zeros(3, n); SV.ww = zeros(3, n); SV.vd = zeros(3, n); SV.wd = zeros(3, n);
  SV.F0 = zeros(3, 1); SV.T0 = zeros(3, 1); SV.Fe = zeros(3, n); SV.Te = zeros(3, n);
  SV.tau = zeros(n, 1);
end
