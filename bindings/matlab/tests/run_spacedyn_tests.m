function failed = run_spacedyn_tests(reference_file, out_dir)
  % The Octave suite of the SpaceDyn-compatible functions
  % (bindings/matlab/spacedyn), run by crates/capi/tests/octave.rs:
  % - SpaceDyn v2r1's own outputs (tests/spacedyn_reference, a two-arm LP
  %   with a prismatic joint: four states and an f_dyn_rk2 trajectory);
  % - the ETS-VII LP (tests/ets7_lp.m) at random states against `spacearm
  %   eval` on robots/ets7.urdf (`reference_file`, written by the Rust
  %   test), and SpaceDyn's own identities;
  % - lp2urdf / urdf2lp round trips (the URDFs written to `out_dir` are
  %   compared key by key with `spacearm eval` by the Rust test);
  % - bad input: an Octave error `spacearm:error` with a one-line message.
  % Prints "N passed, M failed" and returns M.
  global Ez Gravity d_time
  Ez = [0; 0; 1]; Gravity = [0; 0; 0]; d_time = 0.002;
  here = fileparts(mfilename('fullpath'));
  addpath(fullfile(here, 'spacedyn_reference'));
  r = struct('passed', 0, 'failed', 0);

  % --- SpaceDyn's own outputs (1e-10; the trajectory 1e-8) ---
  LP = dual_arm_lp();
  lines = strsplit(strtrim(fileread(fullfile(here, 'spacedyn_reference', 'dual_arm_fixtures.jsonl'))), char(10));
  for k = 1:4
    c = jsondecode(lines{k});
    SV = init_SV(LP);
    SV.R0 = c.R0(:); SV.A0 = c.A0; SV.Q0 = c.Q0(:); SV.q = c.q(:);
    SV.v0 = c.v0(:); SV.w0 = c.w0(:); SV.qd = c.qd(:);
    SV = calc_aa(LP, SV); SV = calc_pos(LP, SV);
    tag = sprintf('SpaceDyn case %d: ', k);
    r = near(r, [tag 'rpy2dc(Q0)'' = A0'], rpy2dc(SV.Q0)', c.A0, 1e-14);
    HH = calc_hh(LP, SV);
    r = near(r, [tag 'calc_hh'], HH, c.HH, 1e-10);
    r = near(r, [tag 'calc_gj 1'], calc_gj(LP, SV, 1), c.GJ1, 1e-10);
    r = near(r, [tag 'calc_gj 2'], calc_gj(LP, SV, 2), c.GJ2, 1e-10);
    j1 = j_num(LP, 1); j2 = j_num(LP, 2);
    r = check(r, [tag 'j_num'], isequal(j1, c.joints1(:)') && isequal(j2, c.joints2(:)'), mat2str(j1));
    r = near(r, [tag 'calc_je 1'], calc_je(LP, SV, j1), c.Jm1, 1e-10);
    r = near(r, [tag 'calc_je 2'], calc_je(LP, SV, j2), c.Jm2, 1e-10);
    [pe, Ae] = f_kin_e(LP, SV, j1);
    r = near(r, [tag 'f_kin_e 1'], [pe Ae], [c.pe1(:) c.Ae1], 1e-10);
    [pe, Ae] = f_kin_e(LP, SV, j2);
    r = near(r, [tag 'f_kin_e 2'], [pe Ae], [c.pe2(:) c.Ae2], 1e-10);
    SV.vd0 = c.vd0(:); SV.wd0 = c.wd0(:); SV.qdd = c.qdd(:); SV.Fe = c.Fe; SV.Te = c.Te;
    % The SpaceDyn v2r1 that wrote the fixtures drops the slide q_3 from
    % the moment arm of the prismatic link 3's inertial force about its
    % joint (its r_ne takes A_3 (-cc_33) where the centroid is at
    % A_3 (Ez q_3 - cc_33); GitHub's SpaceDyn of 2024 has the term, and so
    % has spacearm): a pure torque -(A_3 Ez q_3) x m_3 (vd_3 - g) more on
    % link 3. Its r_ne equals spacearm's with that torque as an end-point
    % load on link 3 (which has an end point), and its f_dyn (whose
    % velocity terms are its r_ne at zero acceleration) equals spacearm's
    % with the torque of zero acceleration the other way.
    Force = r_ne(LP, SV);
    r = check(r, [tag 'r_ne differs from SpaceDyn v2r1 (its prismatic defect)'], ...
              max(abs(Force - c.r_ne(:))) > 1e-3, 'no difference: is the defect gone?');
    r = near(r, [tag 'r_ne = SpaceDyn v2r1 r_ne + its defect'], r_ne(LP, with_defect(LP, SV, 1)), c.r_ne(:), 1e-10);
    SV2 = SV; SV2.tau = c.fdyn_tau(:); SV2.F0 = c.fdyn_F0(:); SV2.T0 = c.fdyn_T0(:);
    SVd = f_dyn(LP, with_defect(LP, SV2, -1));
    r = near(r, [tag 'f_dyn = SpaceDyn v2r1 f_dyn + its defect'], [SVd.vd0; SVd.wd0; SVd.qdd], ...
             [c.fdyn_vd0(:); c.fdyn_wd0(:); c.fdyn_qdd(:)], 1e-10);
    SV2 = f_dyn(LP, SV2);
    % SpaceDyn's identities: HH symmetric positive definite; r_ne of
    % f_dyn's accelerations gives back the loads (r_ne takes Fe, Te as
    % loads the robot exerts, f_dyn as loads on it: the sign flips).
    r = check(r, [tag 'calc_hh symmetric positive definite'], ...
              max(max(abs(HH - HH'))) < 1e-12 * max(abs(HH(:))) && all(eig((HH + HH') / 2) > 0), 'eig');
    SV3 = SV2; SV3.Fe = -SV2.Fe; SV3.Te = -SV2.Te;
    r = near(r, [tag 'r_ne(f_dyn) = [F0; T0; tau]'], r_ne(LP, SV3), [SV2.F0; SV2.T0; SV2.tau], 1e-10);
    r = near(r, [tag 'r_ne - r_ne(acc = 0) = HH acc'], r_ne(LP, SV) - r_ne(LP, at_rest_acc(SV)), ...
             HH * [SV.vd0; SV.wd0; SV.qdd], 1e-10);
  end
  % f_dyn_rk2: SpaceDyn's scheme (RK4, the base quaternion renormalized at
  % every stage, tests/spacedyn_rk4.m, an independent reference) on
  % spacearm's f_dyn with SpaceDyn v2r1's defect gives its trajectory
  % within 1e-8; spacearm's f_dyn_rk2 (the library's step) follows the same
  % scheme without the defect within 1e-10.
  c = jsondecode(lines{5});
  SV = init_SV(LP); SV.q = [0.2; -0.3; 0.05; 0.4; 0.1; -0.2];
  SV = calc_aa(LP, SV); SV = calc_pos(LP, SV);
  tau = @(tt) [2*sin(tt); -cos(2*tt); 0.5; 1.5*cos(tt); -sin(3*tt); 0.3];
  Sa = SV; Sb = SV; Sc = SV;
  for i = 1:500
    Sa.tau = tau(i * d_time); Sb.tau = Sa.tau; Sc.tau = Sa.tau;
    Sa = f_dyn_rk2(LP, Sa);
    Sb = spacedyn_rk4(LP, Sb, @(L, S) f_dyn(L, with_defect(L, S, -1)));
    Sc = spacedyn_rk4(LP, Sc, @f_dyn);
  end
  flat = @(S) [S.R0; S.A0(:); S.q; S.v0; S.w0; S.qd];
  want = [c.R0(:); c.A0(:); c.q(:); c.v0(:); c.w0(:); c.qd(:)];
  r = near(r, 'SpaceDyn v2r1 f_dyn_rk2, 1 s: its scheme on f_dyn + its defect', flat(Sb), want, 1e-8);
  r = near(r, 'f_dyn_rk2 steps as SpaceDyn''s scheme (1 s)', flat(Sa), flat(Sc), 1e-10);
  r = check(r, 'the defect moves the 1 s trajectory', max(abs(flat(Sa) - want)) > 1e-6, 'no difference');
  % ... with the loads SpaceDyn holds over a step: F0, T0 on the base and
  % Fe, Te on the end points (the run specification's base_wrench and
  % external wrenches), 0.2 s.
  Sa = SV; Sa.F0 = [0.5; -0.3; 0.2]; Sa.T0 = [0.05; 0.1; -0.02];
  Sa.Fe(:, 3) = [1; -2; 0.5]; Sa.Te(:, 6) = [0.2; 0.1; -0.3]; Sc = Sa; Sb = SV;
  for i = 1:100
    Sa.tau = tau(i * d_time); Sc.tau = Sa.tau; Sb.tau = Sa.tau;
    Sa = f_dyn_rk2(LP, Sa);
    Sb = f_dyn_rk2(LP, Sb);
    Sc = spacedyn_rk4(LP, Sc, @f_dyn);
  end
  r = near(r, 'f_dyn_rk2 with F0, T0, Fe, Te held steps as SpaceDyn''s scheme', flat(Sa), flat(Sc), 1e-10);
  r = check(r, 'the loads move the trajectory', max(abs(flat(Sa) - flat(Sb))) > 1e-4, 'no difference');

  % --- the SV fields SpaceDyn's functions set ---
  % f_dyn refreshes SV.AA and SV.RR (SpaceDyn's calls calc_aa and calc_pos);
  % f_dyn_rk2 sets SV.Qtn0 (qtn2dc(Qtn0) = A0', [x; y; z; w]) and SV.dQtn0
  % (its rate at the start of the step); calc_vel sets vv, ww; calc_acc vd, wd.
  c = jsondecode(lines{2});
  SV = init_SV(LP); SV.R0 = c.R0(:); SV.A0 = c.A0; SV.q = c.q(:); SV.v0 = c.v0(:); SV.w0 = c.w0(:); SV.qd = c.qd(:);
  SV.tau = c.fdyn_tau(:);
  SVf = f_dyn(LP, SV);
  SVp = calc_pos(LP, calc_aa(LP, SV));
  r = check(r, 'f_dyn refreshes SV.AA and SV.RR', max(abs(SVf.AA(:) - SVp.AA(:))) < 1e-15 && ...
            max(abs(SVf.RR(:) - SVp.RR(:))) < 1e-15 && any(SVp.AA(:) ~= SV.AA(:)), 'AA/RR');
  S1 = f_dyn_rk2(LP, SV); S2 = f_dyn_rk2(LP, S1);
  Qrot = @(Q) quat_rotation([Q(4); Q(1:3)]);
  r = near(r, 'f_dyn_rk2 sets SV.Qtn0 of A0 (SpaceDyn''s order)', [Qrot(S1.Qtn0) Qrot(S2.Qtn0)], [S1.A0 S2.A0], 1e-14);
  r = near(r, 'f_dyn_rk2 sets SV.dQtn0, the quaternion rate', S2.dQtn0, (S2.Qtn0 - S1.Qtn0) / d_time, ...
           1e-3 * max(abs(S2.dQtn0)));
  r = check(r, 'f_dyn_rk2 leaves SV.AA as SpaceDyn does', isequal(S1.AA, SV.AA), 'AA changed');
  Sv = calc_acc(LP, calc_vel(LP, SV));
  r = check(r, 'calc_vel and calc_acc set vv, ww, vd, wd', all(isfield(Sv, {'vv', 'ww', 'vd', 'wd'})) && ...
            isequal(size(Sv.vv), [3 6]) && any(Sv.ww(:)), 'fields');

  % --- an LP numbered otherwise than depth-first (the arms' links alternating) ---
  % Link k of L is link p(k) of the two-arm LP: every output is SpaceDyn's
  % of the original LP in the new numbering.
  p = [1 4 2 5 3 6];
  L = renumbered_lp(LP, p);
  for k = [1 3]
    c = jsondecode(lines{k});
    tag = sprintf('alternating links, case %d: ', k);
    SV = init_SV(L); SV.R0 = c.R0(:); SV.A0 = c.A0; SV.q = c.q(p); SV.v0 = c.v0(:); SV.w0 = c.w0(:); SV.qd = c.qd(p);
    SV.vd0 = c.vd0(:); SV.wd0 = c.wd0(:); SV.qdd = c.qdd(p); SV.Fe = c.Fe(:, p); SV.Te = c.Te(:, p);
    SO = init_SV(LP); SO.R0 = c.R0(:); SO.A0 = c.A0; SO.q = c.q(:); SO.v0 = c.v0(:); SO.w0 = c.w0(:); SO.qd = c.qd(:);
    SO.vd0 = c.vd0(:); SO.wd0 = c.wd0(:); SO.qdd = c.qdd(:); SO.Fe = c.Fe; SO.Te = c.Te;
    b = [1:6, 6 + p];
    r = near(r, [tag 'calc_hh'], calc_hh(L, SV), c.HH(b, b), 1e-10);
    r = near(r, [tag 'calc_gj 1, 2'], [calc_gj(L, SV, 1) calc_gj(L, SV, 2)], [c.GJ1(:, p) c.GJ2(:, p)], 1e-10);
    j1 = j_num(L, 1);
    r = check(r, [tag 'j_num'], isequal(p(j1), c.joints1(:)'), mat2str(j1));
    r = near(r, [tag 'calc_je'], calc_je(L, SV, j1), c.Jm1(:, p), 1e-10);
    [pe, Ae] = f_kin_e(L, SV, j1);
    r = near(r, [tag 'f_kin_e'], [pe Ae], [c.pe1(:) c.Ae1], 1e-10);
    [Pj, Oj] = f_kin_j(L, SV, 1:6);
    [Po, Oo] = f_kin_j(LP, SO, p);
    r = near(r, [tag 'f_kin_j'], [Pj Oj], [Po Oo], 1e-12);
    SA = calc_acc(L, calc_vel(L, calc_pos(L, calc_aa(L, SV))));
    SB = calc_acc(LP, calc_vel(LP, calc_pos(LP, calc_aa(LP, SO))));
    blocks = reshape(1:18, 3, 6);
    r = near(r, [tag 'AA, RR, vv, ww, vd, wd'], [SA.AA SA.RR SA.vv SA.ww SA.vd SA.wd], ...
             [SB.AA(:, reshape(blocks(:, p), 1, [])) SB.RR(:, p) SB.vv(:, p) SB.ww(:, p) SB.vd(:, p) SB.wd(:, p)], 1e-12);
    F = r_ne(LP, SO);
    r = near(r, [tag 'r_ne'], r_ne(L, SV), F(b), 1e-12);
    SV.tau = c.fdyn_tau(p); SO.tau = c.fdyn_tau(:);
    Sf = f_dyn(L, SV); So = f_dyn(LP, SO);
    r = near(r, [tag 'f_dyn'], [Sf.vd0; Sf.wd0; Sf.qdd], [So.vd0; So.wd0; So.qdd(p)], 1e-12);
    for i = 1:5, SV = f_dyn_rk2(L, SV); SO = f_dyn_rk2(LP, SO); end
    r = near(r, [tag 'f_dyn_rk2, 5 steps'], [SV.R0; SV.A0(:); SV.q; SV.v0; SV.w0; SV.qd], ...
             [SO.R0; SO.A0(:); SO.q(p); SO.v0; SO.w0; SO.qd(p)], 1e-12);
  end
  r = near(r, 'alternating links: LP -> URDF -> LP is the depth-first LP', double(urdf2lp_text(lp2urdf(L)).J_type), ...
           double(LP.J_type), 0);

  % --- calc_vel / calc_acc / f_kin_j against finite differences of the poses ---
  c = jsondecode(lines{1});
  SV = init_SV(LP); SV.R0 = c.R0(:); SV.A0 = c.A0; SV.q = c.q(:); SV.v0 = c.v0(:); SV.w0 = c.w0(:); SV.qd = c.qd(:);
  SV.vd0 = c.vd0(:); SV.wd0 = c.wd0(:); SV.qdd = c.qdd(:);
  h = 1e-6;
  at = @(s) moved(SV, s);
  P = @(s) getfield(calc_pos(LP, at(s)), 'RR');
  V = @(s) getfield(calc_vel(LP, at(s)), 'vv');
  SVv = calc_vel(LP, SV); SVa = calc_acc(LP, SV);
  r = near(r, 'calc_vel = d/dt calc_pos', SVv.vv, (P(h) - P(-h)) / (2 * h), 1e-8);
  r = near(r, 'calc_acc = d/dt calc_vel', SVa.vd, (V(h) - V(-h)) / (2 * h), 1e-7);
  [Pj, Oj] = f_kin_j(LP, SV, [1 3]);
  SVp = calc_aa(LP, calc_pos(LP, SV));
  r = near(r, 'f_kin_j: the prismatic joint 3 at RR_3 + A_3 (cc_33 - Ez q_3)', Pj(:, 2), ...
           SVp.RR(:, 3) + SVp.AA(:, 7:9) * (LP.cc(:, 3, 3) - [0; 0; SV.q(3)]), 1e-12);
  r = near(r, 'f_kin_j orientations are AA', Oj, SVp.AA(:, [1:3 7:9]), 1e-12);

  % --- ETS-VII as a SpaceDyn LP, at random states, against spacearm eval ---
  run(reference_file);  % ref_state{k}: eval's inputs and outputs on robots/ets7.urdf
  E = ets7_lp();
  for k = 1:numel(ref_state)
    s = ref_state{k};
    Gravity = s.gravity;
    SV = init_SV(E);
    % docs/MIGRATION.md: the base centroid is at the URDF base origin
    % (c_0 = 0), so R0 = r_b, A0 = A_b, v0 = v_b; w0 = w_b; loads as eval's.
    SV.R0 = s.base_position; SV.A0 = s.A_b; SV.q = s.q;
    SV.v0 = s.base_velocity; SV.w0 = s.base_angular_velocity; SV.qd = s.qd;
    SV.vd0 = s.base_acceleration; SV.wd0 = s.base_angular_acceleration; SV.qdd = s.qdd; SV.tau = s.tau;
    tag = sprintf('ETS-VII state %d: ', k);
    HH = calc_hh(E, SV);
    r = near(r, [tag 'calc_hh = H'], HH, s.H, 1e-12);
    r = near(r, [tag 'r_ne = rne'], r_ne(E, SV), s.rne, 1e-12);
    SVs = SV; SVs.vd0(:) = 0; SVs.wd0(:) = 0; SVs.qdd(:) = 0;
    r = near(r, [tag 'r_ne at zero acceleration = c'], r_ne(E, SVs), s.c, 1e-12);
    SVf = f_dyn(E, SV);
    r = near(r, [tag 'f_dyn = fd'], [SVf.vd0; SVf.wd0; SVf.qdd], s.fd, 1e-12);
    r = near(r, [tag 'HH [v0; w0; qd] = momentum'], HH(1:6, :) * [SV.v0; SV.w0; SV.qd], s.momentum, 1e-12);
    je = j_num(E, 1);
    [pe, Ae] = f_kin_e(E, SV, je);
    r = near(r, [tag 'f_kin_e = hand pose'], [pe Ae], [s.frame_position s.frame_rotation], 1e-12);
    Jm = calc_je(E, SV, je);
    r = near(r, [tag 'calc_je = J_m'], Jm, s.J_m, 1e-12);
    GJ = calc_gj(E, SV, 1);
    r = near(r, [tag 'calc_gj = GJ'], GJ, s.GJ, 1e-12);
    % calc_gj maps qd to the hand velocity at zero momentum (the base
    % moving as the momentum rows require), by finite differences.
    SV0 = SV;
    b = -HH(1:6, 1:6) \ (HH(1:6, 7:end) * SV.qd);
    SV0.v0 = b(1:3); SV0.w0 = b(4:6);
    pos = @(t) f_kin_e(E, moved(SV0, t), je);
    r = near(r, [tag 'calc_gj qd = hand velocity at zero momentum'], GJ(1:3, :) * SV.qd, ...
             (pos(1e-6) - pos(-1e-6)) / 2e-6, 1e-8);
  end
  Gravity = [0; 0; 0];

  % --- the LP cache is keyed by the LP's contents ---
  SV = init_SV(E); SV.q = 0.1 * (1:6)';
  H1 = calc_hh(E, SV);
  E2 = E; E2.m(3) = 2 * E.m(3); E2.mass = E2.m0 + sum(E2.m);
  H2 = calc_hh(E2, SV);
  r = check(r, 'an edited LP gets a new model', abs(H2(1, 1) - H1(1, 1) - E.m(3)) < 1e-9, sprintf('%g', H2(1, 1) - H1(1, 1)));
  r = near(r, 'the first LP still has its own model', calc_hh(E, SV), H1, 0);

  % --- lp2urdf / urdf2lp ---
  fields = {'num_q', 'BB', 'SS', 'S0', 'SE', 'J_type', 'c0', 'cc', 'ce', 'Qi', 'Qe', 'm0', 'm', 'mass', 'inertia0', 'inertia'};
  for pair = {{'two-arm LP', dual_arm_lp()}, {'ETS-VII LP', E}}
    name = pair{1}{1}; L0 = pair{1}{2};
    file = fullfile(out_dir, 'roundtrip.urdf');
    lp2urdf(L0, file);
    L1 = urdf2lp(file);
    for f = fields
      a = L1.(f{1}); b = L0.(f{1});
      if ischar(b), a = double(a); b = double(b); end
      r = near(r, sprintf('%s -> URDF -> LP: %s', name, f{1}), a, b, 1e-12);
    end
  end
  lp2urdf(E, fullfile(out_dir, 'ets7_from_lp.urdf'));
  root = fileparts(fileparts(fileparts(here)));
  lp2urdf(urdf2lp(fullfile(root, 'robots', 'ets7.urdf')), fullfile(out_dir, 'ets7_roundtrip.urdf'));
  D = urdf2lp(fullfile(root, 'robots', 'dual_arm.urdf'));
  r = check(r, 'urdf2lp of dual_arm: prismatic, two end points, an offset base centroid', ...
            strcmp(D.J_type, 'RRRPRRR') && isequal(D.endpoint_names, {'left_hand', 'right_hand'}) && isfield(D, 'base_origin'), ...
            [D.J_type ' ' strjoin(D.endpoint_names, ',')]);
  lp2urdf(D, fullfile(out_dir, 'dual_arm_roundtrip.urdf'));
  planar = ['<robot name="p"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>' ...
            '<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>' ...
            '<joint name="slide" type="planar"><parent link="a"/><child link="b"/></joint></robot>'];
  r = raises(r, 'urdf2lp of a planar joint', @() urdf2lp(planar, 'string', true), 'planar');

  % --- bad input: one-line errors, never a crash ---
  SV = init_SV(E);
  bad = E; bad = rmfield(bad, 'cc');
  r = raises(r, 'LP without cc', @() calc_hh(bad, SV), 'LP has no field `cc`');
  bad = E; bad.BB(3) = 5;
  r = raises(r, 'LP.BB naming a later link', @() calc_hh(bad, SV), 'LP.BB(3)');
  bad = E; bad.J_type(2) = 'S';
  r = raises(r, 'LP.J_type not R or P', @() calc_hh(bad, SV), 'LP.J_type');
  bad = E; bad.m(2) = NaN;
  r = raises(r, 'NaN in LP.m', @() calc_hh(bad, SV), 'LP.m(2) is NaN');
  bad = E; bad.SS(1, 2) = 0;
  r = raises(r, 'LP.SS against LP.BB', @() calc_hh(bad, SV), 'LP.SS(1,2)');
  r = raises(r, 'LP not a struct', @() calc_hh(3, SV), 'LP must be');
  S = SV; S.q = zeros(5, 1);
  r = raises(r, 'wrong-sized SV.q', @() calc_hh(E, S), 'SV.q has 5 entries where the LP needs 6');
  S = SV; S.qd(2) = NaN;
  r = raises(r, 'NaN in SV.qd', @() r_ne(E, S), 'SV.qd(2) is NaN');
  S = SV; S.A0 = 2 * eye(3);
  r = raises(r, 'SV.A0 not a rotation', @() f_dyn(E, S), 'SV.A0 is not a rotation matrix');
  S = rmfield(SV, 'tau');
  r = raises(r, 'SV without tau', @() f_dyn(E, S), 'SV has no field `tau`');
  r = raises(r, 'num_e beyond the end points', @() calc_gj(E, SV, 2), 'num_e = 2');
  Ez = [1; 0; 0];
  r = raises(r, 'Ez other than z', @() calc_hh(E2, SV), 'Ez');
  Ez = [0; 0; 1];
  d_time = [];
  r = raises(r, 'f_dyn_rk2 without d_time', @() f_dyn_rk2(E, SV), 'd_time');
  d_time = 0.002;

  fprintf('%d passed, %d failed\n', r.passed, r.failed);
  failed = r.failed;
end

function S = with_defect(LP, SV, sign)
  % SV with SpaceDyn v2r1's prismatic defect as a pure torque on link 3
  % (an end-point load, Te(:,3)): sign * -(A_3 Ez q_3) x m_3 (vd_3 - g),
  % vd_3 at SV's accelerations (sign = 1, r_ne) or at zero acceleration
  % (sign = -1, f_dyn's velocity terms, which f_dyn takes as a load on it).
  global Gravity
  S = SV;
  if sign < 0
    S = at_rest_acc(SV);
  end
  S = calc_aa(LP, S); S = calc_acc(LP, S);
  s = S.AA(:, 7:9) * [0; 0; SV.q(3)];
  t = -cross(s, LP.m(3) * (S.vd(:, 3) - Gravity));
  S = SV;
  S.Te(:, 3) = SV.Te(:, 3) + sign * t;
end

function S = at_rest_acc(SV)
  S = SV; S.vd0 = zeros(3, 1); S.wd0 = zeros(3, 1); S.qdd = zeros(size(SV.q));
end

function S = moved(SV, t)
  % The state t seconds on at constant velocity (positions only).
  S = SV;
  S.R0 = SV.R0 + t * SV.v0;
  w = SV.w0 * t; a = norm(w);
  if a > 0
    K = tilde(w / a);
    S.A0 = (eye(3) + sin(a) * K + (1 - cos(a)) * K * K) * SV.A0;
  end
  S.q = SV.q + t * SV.qd;
  if isfield(SV, 'qdd') && isfield(SV, 'vd0')
    S.v0 = SV.v0 + t * SV.vd0; S.w0 = SV.w0 + t * SV.wd0; S.qd = SV.qd + t * SV.qdd;
  end
end

function R = quat_rotation(Q)
  % The rotation matrix of a unit quaternion Q = [w; x; y; z].
  w = Q(1); v = Q(2:4);
  R = (w^2 - v' * v) * eye(3) + 2 * (v * v') + 2 * w * tilde(v);
end

function L = urdf2lp_text(text)
  L = urdf2lp(text, 'string', true);
end
