"""The planar and fixed roots through the Python package, against Pinocchio
(pin 4.1) built from the same URDF with JointModelPlanar as the root joint
(planar) and with no root joint (fixed): H, c, inverse and forward
dynamics, the root's momentum, the frame Jacobian and the generalized
Jacobian, within 1e-10 of each quantity's largest entry; the derivatives
on the root (rnea_derivatives, aba_derivatives): on a fixed root
Pinocchio's computeRNEADerivatives / computeABADerivatives directly (the
fixed root's tangent is dq), on both roots the numbers of eval's
derivative keys, a batch its states one by one, and H_r^-1 H_r = I. (On
the planar root the derivatives are checked against central differences
of the root's own dynamics, crates/dynamics/tests/root_derivatives.rs,
which this file checks against Pinocchio's JointModelPlanar.)

Conversion (docs/CONVENTIONS.md, "Root joint"): spacearm's planar root
velocities [xd, yd] are world-frame, Pinocchio's planar joint velocity is
the base frame's, v_pin = T^-1 nu_r with T = diag(Rz(yaw) (2x2), 1, I_n);
so H_r = T^-T M T^-1 and tau_r = T^-T tau_pin. The states keep the base's
linear velocity zero (the yaw rate and the joint rates are not), where
nudot_r = T vdot_pin holds without the rotating-frame term."""

import numpy as np
import pytest

import spacearm
from conftest import ROBOTS, need

TOL = 1e-10
CASES = ["ets7", "ur5"]


@pytest.fixture(scope="module")
def pin():
    try:
        import pinocchio
    except ImportError as e:
        need("Pinocchio (pip install pin==4.1.0)", str(e))
    return pinocchio


def close(ours, ref, what):
    ours, ref = np.asarray(ours), np.asarray(ref)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} vs {ref.shape}"
    err = float(np.abs(ours - ref).max()) / max(1.0, float(np.abs(ref).max()))
    assert err <= TOL, f"{what}: max relative error {err:.3e} > {TOL:g}"


def last_link(model):
    return model.link_names[-1]


def yaw_quat(psi):
    return np.array([np.cos(psi / 2), 0.0, 0.0, np.sin(psi / 2)])


@pytest.mark.parametrize("name", CASES)
def test_fixed_root_against_pinocchio_fixed_base(pin, name):
    path = str(ROBOTS / f"{name}.urdf")
    m = spacearm.Model.from_urdf(path, root="fixed")
    assert m.root == "fixed" and m.nbase == 0
    pm = pin.buildModelFromUrdf(path)
    pd = pm.createData()
    n = m.dof
    assert pm.nv == n
    rng = np.random.default_rng(11)
    frame = last_link(m)
    fid = pm.getFrameId(frame)
    for k in range(3):
        q, qd = rng.uniform(-1.5, 1.5, n), rng.uniform(-1, 1, n)
        qdd, tau = rng.uniform(-1, 1, n), rng.uniform(-5, 5, n)
        g = np.array([0.0, 0.0, -9.81]) if k % 2 else np.zeros(3)
        pm.gravity.linear = g
        st = spacearm.State(q, qd)
        close(m.crba(st), pin.crba(pm, pd, q), "H (fixed)")
        close(m.nonlinear_effects(st, g), pin.nonLinearEffects(pm, pd, q, qd), "c (fixed)")
        close(m.rnea(st, qdd, g), pin.rnea(pm, pd, q, qd, qdd), "rne (fixed)")
        close(m.aba(st, tau, g), pin.aba(pm, pd, q, qd, tau), "fd (fixed)")
        assert m.momentum(st).shape == (0,)
        pin.computeJointJacobians(pm, pd, q)
        pin.updateFramePlacements(pm, pd)
        J = pin.getFrameJacobian(pm, pd, fid, pin.LOCAL_WORLD_ALIGNED)
        j_b, j_m = m.frame_jacobian(st, frame)
        assert j_b.shape == (6, 0)
        close(j_m, J, "J_m (fixed)")
        close(m.generalized_jacobian(st, frame), J, "GJ (fixed) = J_m")


@pytest.mark.parametrize("name", CASES)
def test_planar_root_against_pinocchio_planar_joint(pin, name):
    path = str(ROBOTS / f"{name}.urdf")
    m = spacearm.Model.from_urdf(path, root="planar")
    assert m.root == "planar" and m.nbase == 3
    pm = pin.buildModelFromUrdf(path, pin.JointModelPlanar())
    pd = pm.createData()
    n = m.dof
    assert pm.nv == 3 + n and pm.nq == 4 + n
    rng = np.random.default_rng(12)
    frame = last_link(m)
    fid = pm.getFrameId(frame)
    for k in range(3):
        x, y, psi = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-np.pi, np.pi)
        q, qd = rng.uniform(-1.5, 1.5, n), rng.uniform(-1, 1, n)
        wz = rng.uniform(-1, 1)
        nudot_r = rng.uniform(-1, 1, 3 + n)
        tau = rng.uniform(-5, 5, n)
        g = np.array([0.0, 0.0, -9.81]) if k % 2 else np.zeros(3)
        pm.gravity.linear = g
        c, s = np.cos(psi), np.sin(psi)
        T = np.eye(3 + n)
        T[:2, :2] = [[c, -s], [s, c]]
        Ti = np.linalg.inv(T)
        qp = np.concatenate([[x, y, c, s], q])
        vp = np.concatenate([[0.0, 0.0, wz], qd])
        st = spacearm.State(q, qd, base_position=[x, y, 0.0], base_quaternion=yaw_quat(psi),
                            base_velocity=np.zeros(3), base_angular_velocity=[0.0, 0.0, wz])
        M = pin.crba(pm, pd, qp)
        M = np.triu(M) + np.triu(M, 1).T
        close(m.crba(st), Ti.T @ M @ Ti, "H_r (planar)")
        close(m.nonlinear_effects(st, g), Ti.T @ pin.nonLinearEffects(pm, pd, qp, vp),
              "c_r (planar)")
        close(m.rnea(st, nudot_r, g), Ti.T @ pin.rnea(pm, pd, qp, vp, Ti @ nudot_r),
              "rne (planar)")
        close(m.aba(st, tau, g),
              T @ pin.aba(pm, pd, qp, vp, np.concatenate([np.zeros(3), tau])), "fd (planar)")
        # The root's momentum [P_x, P_y, L_z] (L_z about world z through r_b)
        # from Pinocchio's centroidal momentum (about the CoM, world axes).
        hg = pin.computeCentroidalMomentum(pm, pd, qp, vp)
        com = pin.centerOfMass(pm, pd, qp)
        L_b = hg.angular + np.cross(com - np.array([x, y, 0.0]), hg.linear)
        close(m.momentum(st), [hg.linear[0], hg.linear[1], L_b[2]], "momentum (planar)")
        pin.computeJointJacobians(pm, pd, qp)
        pin.updateFramePlacements(pm, pd)
        J = pin.getFrameJacobian(pm, pd, fid, pin.LOCAL_WORLD_ALIGNED) @ Ti
        j_b, j_m = m.frame_jacobian(st, frame)
        close(np.hstack([j_b, j_m]), J, "[J_b P | J_m] (planar)")
        H_r = Ti.T @ M @ Ti
        gj = J[:, 3:] - J[:, :3] @ np.linalg.solve(H_r[:3, :3], H_r[:3, 3:])
        close(m.generalized_jacobian(st, frame), gj, "GJ (planar)")


def test_root_only_errors():
    m = spacearm.Model.from_urdf(ROBOTS / "ets7.urdf", root="planar")
    st = spacearm.State(np.zeros(m.dof))
    with pytest.raises(ValueError, match="free-root quantity"):
        m.momentum(st, about="com")
    with pytest.raises(ValueError, match="acceleration"):
        m.rnea(st, np.zeros(6 + m.dof))


@pytest.mark.parametrize("name", CASES)
def test_fixed_root_derivatives_against_pinocchio(pin, name):
    path = str(ROBOTS / f"{name}.urdf")
    m = spacearm.Model.from_urdf(path, root="fixed")
    pm = pin.buildModelFromUrdf(path)
    pd = pm.createData()
    n = m.dof
    rng = np.random.default_rng(13)
    q, qd = rng.uniform(-1.5, 1.5, (3, n)), rng.uniform(-3, 3, (3, n))
    qdd, tau = rng.uniform(-2, 2, (3, n)), rng.uniform(-5, 5, (3, n))
    g = np.array([0.0, 0.0, -9.81])
    pm.gravity.linear = g
    st = spacearm.State(q, qd)
    dx, dnu, h = m.rnea_derivatives(st, qdd, gravity=g)
    fx, fnu, minv = m.aba_derivatives(st, tau, gravity=g)
    assert dx.shape == (3, n, n) and minv.shape == (3, n, n)
    for k in range(3):
        r_q, r_v, r_a = pin.computeRNEADerivatives(pm, pd, q[k], qd[k], qdd[k])
        close(dx[k], r_q, "dtau_dq (fixed)")
        close(dnu[k], r_v, "dtau_dv (fixed)")
        close(h[k], np.triu(r_a) + np.triu(r_a, 1).T, "M (fixed)")
        a_q, a_v, a_minv = pin.computeABADerivatives(pm, pd, q[k], qd[k], tau[k])
        close(fx[k], a_q, "ddq_dq (fixed)")
        close(fnu[k], a_v, "ddq_dv (fixed)")
        close(minv[k], np.triu(a_minv) + np.triu(a_minv, 1).T, "Minv (fixed)")


@pytest.mark.parametrize("root", ["planar", "fixed"])
@pytest.mark.parametrize("name", CASES)
def test_root_derivatives_equal_eval_and_one_by_one(name, root):
    m = spacearm.Model.from_urdf(ROBOTS / f"{name}.urdf", root=root)
    n, mb = m.dof, m.nbase
    d = mb + n
    rng = np.random.default_rng(14)
    k_n = 3
    q, qd = rng.uniform(-1.5, 1.5, (k_n, n)), rng.uniform(-3, 3, (k_n, n))
    acc, tau = rng.uniform(-2, 2, (k_n, d)), rng.uniform(-5, 5, (k_n, n))
    g = (0.1, -0.2, -9.81)
    bases = []
    for k in range(k_n):
        if root == "planar":
            bases.append({"base_position": list(rng.uniform(-1, 1, 2)),
                          "base_yaw": float(rng.uniform(-3, 3)),
                          "base_velocity": list(rng.uniform(-2, 2, 2)),
                          "base_yaw_rate": float(rng.uniform(-2, 2))})
        else:
            bases.append({})

    def state(k):
        b = bases[k]
        if root == "fixed":
            return spacearm.State(q[k], qd[k])
        x, y = b["base_position"]
        return spacearm.State(q[k], qd[k], base_position=[x, y, 0.0],
                              base_quaternion=yaw_quat(b["base_yaw"]),
                              base_velocity=b["base_velocity"] + [0.0],
                              base_angular_velocity=[0.0, 0.0, b["base_yaw_rate"]])

    one = [(m.rnea_derivatives(state(k), acc[k], gravity=g),
            m.aba_derivatives(state(k), tau[k], gravity=g)) for k in range(k_n)]
    for k in range(k_n):
        (dx, dnu, h), (fx, fnu, minv) = one[k]
        assert dx.shape == (d, d) and minv.shape == (d, d)
        close(h, m.crba(state(k)), f"H_r ({root})")
        close(minv @ h, np.eye(d), f"H_r^-1 H_r ({root})")
        base_acc = {}
        if root == "planar":
            base_acc = {"base_acceleration": list(acc[k][:2]),
                        "base_yaw_acceleration": float(acc[k][2])}
        rep = m.eval({"q": list(q[k]), "qd": list(qd[k]), **bases[k], **base_acc,
                      "qdd": list(acc[k][mb:]), "tau": list(tau[k]), "gravity": list(g)},
                     derivatives=True)
        for key, got in [("drne_dx", dx), ("drne_dnu", dnu), ("dfd_dx", fx),
                         ("dfd_dnu", fnu), ("dfd_dtau", minv)]:
            want = np.asarray(rep[key])
            assert want.shape == (d, d), key
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * np.abs(want).max(),
                                       err_msg=f"{name} {root} {key}")
    if root == "fixed":
        st = spacearm.State(q, qd)
    else:
        st = spacearm.State(q, qd,
                            base_position=[[*b["base_position"], 0.0] for b in bases],
                            base_quaternion=[yaw_quat(b["base_yaw"]) for b in bases],
                            base_velocity=[[*b["base_velocity"], 0.0] for b in bases],
                            base_angular_velocity=[[0.0, 0.0, b["base_yaw_rate"]] for b in bases])
    batch = (m.rnea_derivatives(st, acc, gravity=g), m.aba_derivatives(st, tau, gravity=g))
    for k in range(k_n):
        for b, o in zip(batch[0] + batch[1], one[k][0] + one[k][1]):
            np.testing.assert_array_equal(b[k], o)


def test_task_rates_on_the_planar_and_fixed_roots():
    """Eq. 16 on the root (the library's TaskConstrained::rates): on the
    air-bearing table the yaw-only coupling keeps the base yaw (zero
    momentum: nu_b = -H_b^-1 H_bm qd from the root's H_r) while the hand
    moves at the commanded x, y velocity (the root's generalized Jacobian);
    on a fixed root the hand velocity J_v qd is the command (least squares,
    pinv). Checked through H and the Jacobians, not the task code."""
    m = spacearm.Model.from_urdf(str(ROBOTS / "airbearing_planar.urdf"), root="planar")
    st = m.zero_state()
    st.q[:] = [0.3, -0.5, 0.8]
    v = np.array([0.05, -0.02, 0.7])  # z is not a planar task row
    qd = m.task_rates(st, "hand", v, space="linear")
    h = m.crba(st)
    nu_b = -np.linalg.solve(h[:3, :3], h[:3, 3:] @ qd)
    assert abs(nu_b[2]) < 1e-14 * np.abs(qd).max()
    gj = m.generalized_jacobian(st, "hand")
    np.testing.assert_allclose(gj[:2] @ qd, v[:2], atol=1e-13)
    # The yaw rate of the hand (eq. 17's planar row) with the base yaw kept.
    qd = m.task_rates(st, "hand", [0.0, 0.0, 0.2], space="angular", solver="pinv")
    nu_b = -np.linalg.solve(h[:3, :3], h[:3, 3:] @ qd)
    assert abs(nu_b[2]) < 1e-13 * np.abs(qd).max()
    np.testing.assert_allclose(gj[5] @ qd, 0.2, atol=1e-13)

    f = spacearm.Model.from_urdf(str(ROBOTS / "ur5.urdf"), root="fixed")
    st = f.zero_state()
    st.q[:] = [0.1, 0.5, -0.5, 0.3, 0.2, 0.1]
    v = np.array([0.1, 0.0, -0.05])
    qd = f.task_rates(st, "tool0", v, space="linear", solver="pinv")
    _, jm = f.frame_jacobian(st, "tool0")
    np.testing.assert_allclose(jm[:3] @ qd, v, atol=1e-12)
    with pytest.raises(spacearm.SpacearmError, match="least-squares solver.*pinv"):
        f.task_rates(st, "tool0", v, space="linear")
