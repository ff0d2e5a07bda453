function SV = f_dyn_rk2(LP, SV)
  % f_dyn_rk2  One step of the global d_time seconds of SpaceDyn's
  % free-floating dynamics, as SpaceDyn's f_dyn_rk2 (4th-order Runge-Kutta,
  % the base attitude as a unit quaternion): SV.tau, F0, T0, Fe, Te held
  % over the step; updates SV.R0, A0, q, v0, w0, qd. The step is a run of
  % the library's one run specification (spacearm_simulate: the law
  % `constant`, one RK4 step of d_time), as `spacearm simulate` and
  % Python's Model.simulate run.
  [SV.R0, SV.A0, SV.q, SV.v0, SV.w0, SV.qd] = spacearm_mex('sd_rk', LP, SV);
end
