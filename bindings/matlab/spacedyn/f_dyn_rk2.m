function SV = f_dyn_rk2(LP, SV)
  % f_dyn_rk2  One step of the global d_time seconds of SpaceDyn's
  % free-floating dynamics, as SpaceDyn's f_dyn_rk2 (4th-order Runge-Kutta,
  % the base attitude as a unit quaternion): SV.tau, F0, T0, Fe, Te held
  % over the step; updates SV.R0, A0, q, v0, w0, qd and, as SpaceDyn's,
  % SV.Qtn0 (the base quaternion after the step, SpaceDyn's order
  % [x; y; z; w], qtn2dc(Qtn0) = A0') and SV.dQtn0 (its rate at the start
  % of the step, w2dQtn(w0, Qtn0)); SV.AA and SV.RR stay those of the
  % start, as SpaceDyn leaves them (calc_aa, calc_pos refresh them). The
  % step is a run of the library's one run specification
  % (spacearm_simulate: the law `constant`, one RK4 step of d_time), as
  % `spacearm simulate` and Python's Model.simulate run.
  w0 = SV.w0(:);
  [SV.R0, SV.A0, SV.q, SV.v0, SV.w0, SV.qd, q1, q0] = spacearm_mex('sd_rk', LP, SV);
  SV.Qtn0 = [q1(2:4); q1(1)];
  % dQ/dt = 1/2 [w0 x Q_v + q_w w0; -w0 . Q_v] for Q = [Q_v; q_w] (SpaceDyn's w2dQtn).
  v = q0(2:4); s = q0(1);
  SV.dQtn0 = 0.5 * [s * w0 + cross(w0, v); -w0' * v];
end
