function SV = spacedyn_rk4(LP, SV, fdyn)
  % One step of the global d_time by SpaceDyn's f_dyn_rk2 scheme, written
  % here from its documentation as the tests' independent reference: the
  % classic 4th-order Runge-Kutta on (R0, Q, v0, w0, q, qd), the base
  % attitude a unit quaternion Q = [w; x; y; z] of A0 with
  % dQ/dt = 1/2 [0; w0] (x) Q, renormalized at every stage and at the end;
  % `fdyn(LP, SV)` gives the accelerations (SV.tau, F0, T0, Fe, Te held).
  global d_time
  h = d_time;
  Q = quat(SV.A0);
  y = {SV.R0, Q, SV.v0, SV.w0, SV.q, SV.qd};
  k = cell(4, 1);
  st = y;
  for stage = 1:4
    S = SV;
    S.R0 = st{1}; S.A0 = rot(st{2}); S.v0 = st{3}; S.w0 = st{4}; S.q = st{5}; S.qd = st{6};
    S = fdyn(LP, S);
    k{stage} = {st{3}, qrate(st{2}, st{4}), S.vd0, S.wd0, st{6}, S.qdd};
    if stage < 4
      c = h / 2 * (stage < 3) + h * (stage == 3);
      for f = 1:6
        st{f} = y{f} + c * k{stage}{f};
      end
      st{2} = st{2} / norm(st{2});
    end
  end
  for f = 1:6
    y{f} = y{f} + h / 6 * (k{1}{f} + 2 * k{2}{f} + 2 * k{3}{f} + k{4}{f});
  end
  y{2} = y{2} / norm(y{2});
  SV.R0 = y{1}; SV.A0 = rot(y{2}); SV.v0 = y{3}; SV.w0 = y{4}; SV.q = y{5}; SV.qd = y{6};
end

function d = qrate(Q, w)
  % 1/2 [0; w] (x) Q, Hamilton product, w in the inertial frame.
  s = Q(1); u = Q(2:4);
  d = 0.5 * [-w' * u; s * w + cross(w, u)];
end

function A = rot(Q)
  s = Q(1); u = Q(2:4);
  A = (s^2 - u' * u) * eye(3) + 2 * (u * u') + 2 * s * [0 -u(3) u(2); u(3) 0 -u(1); -u(2) u(1) 0];
end

function Q = quat(A)
  % The unit quaternion of a rotation matrix (largest-pivot branch).
  t = trace(A);
  [~, i] = max([t, A(1, 1), A(2, 2), A(3, 3)]);
  switch i
    case 1
      s = 2 * sqrt(1 + t); Q = [s / 4; (A(3, 2) - A(2, 3)) / s; (A(1, 3) - A(3, 1)) / s; (A(2, 1) - A(1, 2)) / s];
    case 2
      s = 2 * sqrt(1 + A(1, 1) - A(2, 2) - A(3, 3)); Q = [(A(3, 2) - A(2, 3)) / s; s / 4; (A(1, 2) + A(2, 1)) / s; (A(1, 3) + A(3, 1)) / s];
    case 3
      s = 2 * sqrt(1 + A(2, 2) - A(1, 1) - A(3, 3)); Q = [(A(1, 3) - A(3, 1)) / s; (A(1, 2) + A(2, 1)) / s; s / 4; (A(2, 3) + A(3, 2)) / s];
    otherwise
      s = 2 * sqrt(1 + A(3, 3) - A(1, 1) - A(2, 2)); Q = [(A(2, 1) - A(1, 2)) / s; (A(1, 3) + A(3, 1)) / s; (A(2, 3) + A(3, 2)) / s; s / 4];
  end
  Q = Q / norm(Q);
end
