function failed = run_tests(reference_file, urdf_file)
  % The Octave suite of the spacearm package: spacearm.Model on ETS-VII
  % against reference values computed by the Rust library
  % (crates/capi/tests/octave.rs writes `reference_file`), the identities
  % of the equations of motion, and bad input raising `spacearm:error`
  % with the library's one-line message. Prints "N passed, M failed" and
  % returns the number of failures.
  run(reference_file);  % defines x, nu, nu_dot, tau, xi and the ref_* values
  m = spacearm.Model(urdf_file);
  r = struct('passed', 0, 'failed', 0);
  r = check(r, 'sizes', m.nq == 6 && m.nv == 6 && m.nx == 13 && m.nnu == 12, 'ETS-VII sizes');
  r = check(r, 'joint names', strcmp(m.joint_names{1}, 'joint1'), m.joint_names{1});
  H = m.crba(x, nu);
  r = near(r, 'H', H, ref_H, 1e-12);
  r = check(r, 'H symmetric positive definite', isequal(H, H') && all(eig(H) > 0), 'eig');
  r = near(r, 'c', m.nonlinear_effects(x, nu), ref_c, 1e-12);
  r = near(r, 'rnea', m.rnea(x, nu, nu_dot), ref_rnea, 1e-12);
  a = m.aba(x, nu, tau);
  r = near(r, 'aba', a, ref_aba, 1e-12);
  r = near(r, 'rnea of aba gives back tau', m.rnea(x, nu, a), [zeros(6, 1); tau], 1e-10);
  r = near(r, 'momentum', m.momentum(x, nu), ref_momentum, 1e-12);
  r = near(r, 'momentum = H(1:6,:) nu', m.momentum(x, nu), H(1:6, :) * nu, 1e-12);
  r = near(r, 'momentum about the CoM', m.momentum(x, nu, 'com'), ref_momentum_com, 1e-12);
  r = near(r, 'centre of mass', m.center_of_mass(x, nu), ref_com, 1e-12);
  [p, R] = m.frame_pose(x, 'hand');
  r = near(r, 'hand position', p, ref_hand_position, 1e-12);
  r = near(r, 'hand rotation', R, ref_hand_rotation, 1e-12);
  [Jb, Jm] = m.frame_jacobian(x, 'hand');
  r = near(r, 'J_b', Jb, ref_J_b, 1e-12);
  r = near(r, 'J_m', Jm, ref_J_m, 1e-12);
  G = m.generalized_jacobian(x, 'hand');
  r = near(r, 'GJ', G, ref_GJ, 1e-12);
  r = near(r, 'GJ maps qd at zero momentum', G * nu(7:end), ...
       Jb * (-(H(1:6, 1:6) \ (H(1:6, 7:end) * nu(7:end)))) + Jm * nu(7:end), 1e-10);
  qd = m.reactionless_rates(x, xi);
  r = near(r, 'eq. 10 rates', qd, ref_reactionless, 1e-12);
  r = near(r, 'RNS projector', m.rns_projector(x), ref_projector, 1e-12);
  r = near(r, 'eq. 9 rates', m.general_rates(x, c_m, xi), ref_general, 1e-12);
  r = near(r, 'eq. 11 rates', m.suppression_rates(x, gain, delta_x_b), ref_suppression, 1e-12);
  r = near(r, 'eq. 12 rates', m.suppression_rates(x, gain, delta_x_b, xi), ref_superposition, 1e-12);
  r = near(r, 'eq. 12 = eq. 11 + eq. 10', ref_superposition, ref_suppression + ref_reactionless, 1e-12);
  r = near(r, 'eq. 16 rates', m.task_rates(x, 'hand', task_rate), ref_task16, 1e-12);
  r = near(r, 'eq. 16 meets the task', Jm(1:3, :) * ref_task16 + Jb(1:3, 1:6) * ...
           (-(H(1:6, 1:6) \ (H(1:6, 7:end) * ref_task16))), task_rate, 1e-9);
  r = near(r, 'eq. 17 rates', m.task_rates(x, 'hand', task_rate, 'angular', 'dls', 1e-3), ref_task17, 1e-12);
  r = raises(r, 'unknown solver', @() m.task_rates(x, 'hand', task_rate, 'linear', 'magic'), 'unknown solver');
  y = m.step([x; nu], tau, 0.001);
  r = near(r, 'one RK4 step', y, ref_step, 1e-12);
  % Every derivative of `spacearm eval --derivatives` (the library's table).
  keys = spacearm.Model.derivative_keys();
  r = check(r, 'derivative keys', numel(keys) == numel(fieldnames(ref_deriv)) && any(strcmp(keys, 'dfd_dx')), ...
            strjoin(keys', ','));
  for k = 1:numel(keys)
    D = m.derivative(x, nu, keys{k}, 'nu_dot', nu_dot, 'tau', tau, 'frame', 'hand');
    r = near(r, ['derivative ' keys{k}], D, ref_deriv.(keys{k}), 1e-12);
  end
  r = raises(r, 'a frame key without a frame', @() m.derivative(x, nu, 'dframe_pose_dx'), 'give a frame');
  r = raises(r, 'an unknown derivative key', @() m.derivative(x, nu, 'dfoo'), 'unknown derivative key');
  % simulate: the run specification; the constant law over 10 RK4 steps is
  % 10 steps of `step` (the Simulator against the bare integrator), a base
  % wrench held moves the base, T records [t; y] per step.
  w = [0.5; -0.2; 0.1; 0.02; 0; -0.03];
  y10 = [x; nu];
  for k = 1:10, y10 = m.step(y10, tau, 0.001); end
  [ys, T] = m.simulate([x; nu], 'law', 'constant', 'tau', tau, 'duration', 0.01, 'dt', 0.001);
  r = near(r, 'simulate constant = 10 steps', ys, y10, 1e-12);
  r = check(r, 'simulate records [t; y] per step', isequal(size(T), [1 + numel(y10), 11]), mat2str(size(T)));
  r = near(r, 'simulate: the recorded times', T(1, :), 0:0.001:0.01, 1e-15);
  r = near(r, 'simulate: the first sample is y0, the last the final y', T(2:end, [1 end]), [[x; nu] ys], 1e-15);
  yw = m.simulate([x; nu], 'law', 'constant', 'tau', tau, 'duration', 0.01, 'dt', 0.001, 'base_wrench', w);
  acc = m.aba(x, nu, tau, w) - m.aba(x, nu, tau);
  r = check(r, 'simulate holds base_wrench', abs((yw(1) - ys(1)) / (0.5 * 0.01^2) - acc(1)) < 1e-3 * abs(acc(1)), ...
            sprintf('%g vs %g', (yw(1) - ys(1)) / (0.5 * 0.01^2), acc(1)));
  yp = m.simulate([x; nu], 'law', 'pd', 'kp', 2, 'kd', 0.5, 'duration', 0.01, 'dt', 0.001, 'integrator', 'rk4');
  r = check(r, 'simulate pd moves the joints', numel(yp) == numel(ys) && all(isfinite(yp)), 'pd');
  r = raises(r, 'simulate with an unknown key', @() m.simulate([x; nu], 'law', 'passive', 'duration', 0.01, ...
             'dt', 0.001, 'gian', 2), '`gian`');
  r = raises(r, 'simulate with an unknown law', @() m.simulate([x; nu], 'law', 'magic', 'duration', 1, 'dt', 0.1), 'magic');
  % discrete_step: the step of `step`, and B against central differences
  % of `step` (the tangent's attitude rows from the quaternions).
  h = 0.01;
  [y1, A, B] = m.discrete_step([x; nu], tau, h);
  r = near(r, 'discrete_step = step', y1, m.step([x; nu], tau, h), 1e-14);
  Bfd = zeros(size(B));
  for j = 1:numel(tau)
    e = zeros(size(tau)); e(j) = 1e-6;
    Bfd(:, j) = tangent_difference(m.step([x; nu], tau + e, h), m.step([x; nu], tau - e, h)) / 2e-6;
  end
  r = near(r, 'discrete_step B = d step / d tau', B, Bfd, 1e-7 * max(abs(B(:))));
  r = check(r, 'discrete_step A size', isequal(size(A), [24 24]), mat2str(size(A)));
  r = raises(r, 'discrete_step method', @() m.discrete_step([x; nu], tau, h, 'euler'), 'unknown step method');
  r = raises(r, 'flex_step before set_flexible_base', @() m.flex_step([x; nu], tau, 0.001), 'no flexible base');
  m.set_flexible_base(flex_K, flex_D);
  r = near(r, 'one flexible-base step', m.flex_step([x; nu], tau, 0.001), ref_flex_step, 1e-12);
  r = near(r, 'flex_discrete_step = flex_step', m.flex_discrete_step([x; nu], tau, 0.001), ref_flex_step, 1e-12);
  r = raises(r, 'indefinite K_b', @() m.set_flexible_base(-flex_K, flex_D), 'stiffness');
  m.set_gravity([0; 0; -9.81]);
  r = near(r, 'c with gravity', m.nonlinear_effects(x, nu), ref_c_gravity, 1e-12);
  m.set_gravity([0; 0; 0]);

  r = raises(r, 'wrong-sized x', @() m.crba(x(1:12), nu), '`x` has 12 entries where the model needs 13');
  bad = x; bad(9) = NaN;
  r = raises(r, 'NaN in x', @() m.crba(bad, nu), '`x`[8] is NaN');
  bad = x; bad(4) = 2;
  r = raises(r, 'non-unit quaternion', @() m.crba(bad, nu), 'quaternion');
  r = raises(r, 'unknown frame', @() m.frame_pose(x, 'elbow'), 'no link or frame `elbow`');
  r = raises(r, 'missing file', @() spacearm.Model('/nonexistent/robot.urdf'), '/nonexistent/robot.urdf');
  r = raises(r, 'malformed URDF', @() spacearm.Model('<robot name="r"><link', 'string', true), 'spacearm_model_from_urdf_string');
  r = raises(r, 'unknown base frame', @() spacearm.Model(urdf_file, 'base_frame', 'nowhere'), 'nowhere');
  s = spacearm.Model(urdf_file, 'base_body', [1000, 0, 0, 0]);
  r = check(r, 'base_body option', abs(s.total_mass - ref_mass_with_base_body) < 1e-9, ...
        sprintf('%g vs %g', s.total_mass, ref_mass_with_base_body));
  clear s

  % The root choice (docs/CONVENTIONS.md, "Root joint"): planar and fixed
  % roots give `spacearm eval --root`'s numbers (root_planar, root_fixed).
  for c = {{'planar', root_planar, 3}, {'fixed', root_fixed, 0}}
    [name, ref, mb] = deal(c{1}{:});
    t = ['root ' name ': '];
    mr = spacearm.Model(urdf_file, 'root', name);
    r = check(r, [t 'sizes'], mr.nbase == mb && mr.nnu == mb + 6 && mr.nx == 13 && ...
              mr.nq == 6 && mr.nv == 6 && strcmp(mr.root, name), sprintf('nbase %d, nnu %d', mr.nbase, mr.nnu));
    r = check(r, [t 'q_names, v_names'], isequal(mr.q_names(:)', ref.q_names) && ...
              isequal(mr.v_names(:)', ref.v_names), strjoin(mr.q_names, ','));
    r = check(r, [t 'base_names'], numel(mr.base_names) == mb && (mb == 0 || strcmp(mr.base_names{3}, 'wz')), ...
              strjoin(mr.base_names, ','));
    H = mr.crba(ref.x, ref.nu);
    r = near(r, [t 'H'], H, ref.H, 1e-12);
    r = near(r, [t 'c'], mr.nonlinear_effects(ref.x, ref.nu), ref.c, 1e-12);
    r = near(r, [t 'rnea'], mr.rnea(ref.x, ref.nu, ref.nu_dot), ref.rne, 1e-12);
    a = mr.aba(ref.x, ref.nu, ref.tau);
    r = near(r, [t 'aba'], a, ref.fd, 1e-12);
    r = near(r, [t 'rnea of aba gives back tau'], mr.rnea(ref.x, ref.nu, a), [zeros(mb, 1); ref.tau], 1e-10);
    [p, R] = mr.frame_pose(ref.x, 'hand');
    r = near(r, [t 'hand pose'], [p R], [ref.frame_position ref.frame_rotation], 1e-12);
    [Jb, Jm] = mr.frame_jacobian(ref.x, 'hand');
    r = near(r, [t 'J_m'], Jm, ref.J_m, 1e-12);
    if mb > 0
      r = near(r, [t 'momentum'], mr.momentum(ref.x, ref.nu), ref.momentum, 1e-12);
      r = near(r, [t 'J_b'], Jb, ref.J_b, 1e-12);
      r = near(r, [t 'GJ'], mr.generalized_jacobian(ref.x, 'hand'), ref.GJ, 1e-12);
    else
      r = check(r, [t 'no momentum, no J_b'], isempty(mr.momentum(ref.x, ref.nu)) && isempty(Jb), 'not empty');
      r = near(r, [t 'GJ = J_m'], mr.generalized_jacobian(ref.x, 'hand'), ref.J_m, 1e-12);
    end
    y = mr.step([ref.x; ref.nu], ref.tau, 0.001);
    r = check(r, [t 'step keeps the layout [x; nu]'], numel(y) == 13 + mb + 6 && y(3) == ref.x(3), 'size');
    % The RNS on the root (the C laws on the root's coupling rows): the
    % full kind's reactionless rates leave the root's momentum zero with
    % the base still (planar [P_x; P_y; L_z]); on a fixed root P = E.
    qd0 = mr.reactionless_rates(ref.x, xi, 'full');
    if mb > 0
      r = near(r, [t 'reactionless rates: zero root momentum'], mr.momentum(ref.x, [zeros(mb, 1); qd0]), zeros(mb, 1), 1e-12);
    else
      r = near(r, [t 'reactionless rates on a fixed root: every rate'], qd0, xi, 1e-12);
    end
    % Eq. 16 on the root (the root's coupling and task rows, more joints
    % than rows: least squares in the RNS): the hand moves at the command
    % with zero momentum (planar: its x, y rows through GJ; fixed: J_v).
    v16 = [0.01; -0.02; 0.005];
    r = raises(r, [t 'eq. 16 on 6 joints needs a least-squares solver'], @() mr.task_rates(ref.x, 'hand', v16, 'linear'), 'least-squares solver');
    q16 = mr.task_rates(ref.x, 'hand', v16, 'linear', 'pinv');
    if mb > 0
      G = mr.generalized_jacobian(ref.x, 'hand');
      r = near(r, [t 'eq. 16: the hand''s x, y velocity'], G(1:2, :) * q16, v16(1:2), 1e-12);
    else
      r = near(r, [t 'eq. 16: the hand velocity'], Jm(1:3, :) * q16, v16, 1e-12);
    end
    % Every derivative `eval --derivatives` gives on the root.
    dk = fieldnames(ref.deriv);
    for k = 1:numel(dk)
      D = mr.derivative(ref.x, ref.nu, dk{k}, 'nu_dot', ref.nu_dot, 'tau', ref.tau, 'frame', 'hand');
      r = near(r, [t 'derivative ' dk{k}], D, ref.deriv.(dk{k}), 1e-12);
    end
    r = check(r, [t 'derivative keys'], any(strcmp(dk, 'dfd_dx')) && (mb > 0 || ~any(strcmp(dk, 'dmomentum_dx'))), strjoin(dk', ','));
    if mb == 0
      r = raises(r, [t 'no momentum derivative'], @() mr.derivative(ref.x, ref.nu, 'dmomentum_dx'), 'fixed root');
    end
    r = raises(r, [t 'nu of the free root'], @() mr.crba(ref.x, zeros(12, 1)), sprintf('`nu` has 12 entries where the model needs %d', mb + 6));
    clear mr
  end
  r = raises(r, 'unknown root', @() spacearm.Model(urdf_file, 'root', 'rolling'), 'unknown root `rolling`');
  fprintf('%d passed, %d failed\n', r.passed, r.failed);
  failed = r.failed;
end

function t = tangent_difference(a, b)
  % [dr_b; dtheta_b; the rest] of two flat states y = [r_b; Q_b; q; nu]:
  % dtheta_b = 2 vec((Q_a - Q_b) (x) conj(Q_b)), Q = [w; x; y; z].
  d = a(4:7) - b(4:7); c = [b(4); -b(5:7)];
  v = d(1) * c(2:4) + c(1) * d(2:4) + cross(d(2:4), c(2:4));
  t = [a(1:3) - b(1:3); 2 * v; a(8:end) - b(8:end)];
end
