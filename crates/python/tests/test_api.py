"""Bad input raises Python exceptions with the Rust messages (never a
crash), models pickle and change, threads give the results of one thread,
and the RNS functions satisfy their defining equations."""

import pickle
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import spacearm
from conftest import ROBOTS, random_state


def test_bad_shapes_nan_and_names_raise_value_errors(robots):
    m = robots["ets7"]
    st = m.zero_state()
    with pytest.raises(ValueError, match="`q` has shape"):
        m.crba(spacearm.State(np.zeros(5)))
    with pytest.raises(ValueError, match="not finite"):
        m.crba(spacearm.State([0, 0, np.nan, 0, 0, 0]))
    with pytest.raises(ValueError, match="state 3: `q`"):
        q = np.zeros((5, 6))
        q[3, 1] = np.inf
        m.crba(spacearm.State(q))
    with pytest.raises(ValueError, match="no link or frame `nose`"):
        m.frame_pose(st, "nose")
    with pytest.raises(ValueError, match="`tau` has shape"):
        m.aba(st, np.zeros(4))
    with pytest.raises(ValueError, match="`acceleration` has shape"):
        m.rnea(st, np.zeros(6))
    with pytest.raises(ValueError, match="no link or frame `nose`"):
        m.rnea(st, np.zeros(12), wrenches={"nose": ([1, 0, 0], [0, 0, 0])})
    with pytest.raises(ValueError, match="is zero"):
        m.crba(spacearm.State(np.zeros(6), base_quaternion=[0, 0, 0, 0]))
    with pytest.raises(ValueError, match="not orthonormal"):
        m.crba(spacearm.State(np.zeros(6), base_rotation=2 * np.eye(3)))
    with pytest.raises(ValueError, match="determinant"):
        m.crba(spacearm.State(np.zeros(6), base_rotation=np.diag([1.0, 1.0, -1.0])))
    with pytest.raises(ValueError, match="both given"):
        spacearm.State(np.zeros(6), base_rotation=np.eye(3), base_quaternion=[1, 0, 0, 0])
    with pytest.raises(ValueError, match="has 3 states, another argument has 4"):
        spacearm.State(np.zeros((3, 6)), base_position=np.zeros((4, 3)))
    with pytest.raises(ValueError, match="`kind`"):
        m.rns_projector(st, kind="both")
    with pytest.raises(ValueError, match="unknown solver"):
        m.task_rates(st, "hand", [0, 0.1, 0], solver="magic")
    with pytest.raises(ValueError, match="needs `k_max`"):
        m.task_rates(st, "hand", [0, 0.1, 0], solver="adjoint")
    with pytest.raises(ValueError, match="`about`"):
        m.momentum(st, about="moon")
    with pytest.raises(ValueError, match="not an array of numbers"):
        m.aba(st, ["a"] * 6)


def test_bad_robots_raise_model_errors(tmp_path):
    with pytest.raises(spacearm.ModelError, match="cannot read"):
        spacearm.Model.from_urdf(tmp_path / "missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'>")
    with pytest.raises(spacearm.ModelError) as e:
        spacearm.Model.from_urdf(bad)
    assert str(bad) in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(spacearm.ModelError):
        spacearm.Model.from_urdf_string("")
    assert issubclass(spacearm.ModelError, ValueError)
    with pytest.raises(spacearm.ModelError, match="base_frame|no link|unknown"):
        spacearm.Model.from_urdf(ROBOTS / "ets7.urdf", base_frame="nowhere")


def test_models_pickle_and_change(robots):
    m = robots["ets7"]
    heavier = m.with_link_inertial("link3", mass=20.0, com=[0.1, 0, 0],
                                   inertia=[0.5, 0.6, 0.7, 0.0, 0.0, 0.0])
    link3 = [l for l in m.link_names if l == "link3"]
    assert link3, m.link_names
    assert heavier.total_mass != m.total_mass
    for model in (m, heavier):
        back = pickle.loads(pickle.dumps(model))
        st = random_state(model, np.random.default_rng(1))
        np.testing.assert_array_equal(back.crba(st), model.crba(st))
        assert back.joint_names == model.joint_names
    with pytest.raises(ValueError, match="no link `nolink`"):
        m.with_link_inertial("nolink", mass=1.0, inertia=np.eye(3))
    with pytest.raises(spacearm.ModelError):
        m.with_link_inertial("link3", mass=-1.0, inertia=np.eye(3))
    # A truly negative principal moment loads as written, with a warning
    # naming the link (as Pinocchio loads it; docs/CONVENTIONS.md).
    odd = m.with_link_inertial("link3", mass=1.0, inertia=np.diag([1.0, 1.0, -5.0]))
    assert any("link `link3`: negative principal moment" in w for w in odd.warnings), odd.warnings
    body = spacearm.Model.from_urdf(ROBOTS / "ets7.urdf", base_body=(1000.0, [0, 0, 0.1], np.eye(3) * 200))
    assert pickle.loads(pickle.dumps(body)).total_mass == body.total_mass
    assert m.dof == 6 and len(m.frame_names) >= 7 and isinstance(m.warnings, list)


def test_batches_equal_the_states_one_by_one(robots):
    m = robots["dual_arm"]
    rng = np.random.default_rng(2)
    st = random_state(m, rng, n_states=100, rotation=True)
    tau = rng.normal(size=(100, m.dof))
    spacearm.set_num_threads(1)
    serial = (m.crba(st), m.aba(st, tau), m.frame_jacobian(st, m.frame_names[-1])[1])
    spacearm.set_num_threads(0)
    parallel = (m.crba(st), m.aba(st, tau), m.frame_jacobian(st, m.frame_names[-1])[1])
    for a, b in zip(serial, parallel):
        np.testing.assert_array_equal(a, b)
    for k in (0, 37, 99):
        one = st[k]
        np.testing.assert_array_equal(m.crba(one), serial[0][k])
        np.testing.assert_array_equal(m.aba(one, tau[k]), serial[1][k])
    assert serial[0].shape == (100, 6 + m.dof, 6 + m.dof)


def test_threads_give_the_results_of_one_thread(robots):
    m = robots["iiwa7"]
    states = [random_state(m, np.random.default_rng(k), n_states=200) for k in range(8)]
    one = [m.crba(s) for s in states]
    with ThreadPoolExecutor(max_workers=4) as ex:
        many = list(ex.map(m.crba, states))
    for a, b in zip(one, many):
        np.testing.assert_array_equal(a, b)


def test_external_wrench_enters_through_the_jacobian_transpose(robots):
    m = robots["ur5"]
    rng = np.random.default_rng(4)
    st = random_state(m, rng)
    frame = m.frame_names[-1]
    acc = rng.normal(size=6 + m.dof)
    f, t = rng.normal(size=3), rng.normal(size=3)
    jb, jm = m.frame_jacobian(st, frame)
    J = np.hstack([jb, jm])
    with_w = m.rnea(st, acc, wrenches={frame: (f, t)})
    np.testing.assert_allclose(with_w, m.rnea(st, acc) - J.T @ np.concatenate([f, t]), atol=1e-9)
    # Forward dynamics with the wrench inverts inverse dynamics with it.
    tau = with_w[6:]
    nudot = m.aba(st, tau, wrenches=[(frame, f, t)])
    back = m.rnea(st, nudot, wrenches={frame: (f, t)})
    np.testing.assert_allclose(back[:6], 0, atol=1e-8)


def test_rns_functions_satisfy_their_equations(robots):
    m = robots["ets7"]
    rng = np.random.default_rng(6)
    st = random_state(m, rng)
    c = m.coupling_inertia(st)
    h = m.crba(st)
    np.testing.assert_allclose(c["H_b"], h[:6, :6], atol=1e-12)
    np.testing.assert_allclose(c["H_bm"], h[:6, 6:], atol=1e-12)
    assert abs(c["total_mass"] - m.total_mass) < 1e-9
    P = m.rns_projector(st)
    np.testing.assert_allclose(P @ P, P, atol=1e-10)
    np.testing.assert_allclose(c["H_wm_tilde"] @ P, 0, atol=1e-9)
    dim, sv = m.rns_dim(st)
    B = m.rns_basis(st)
    assert B.shape == (6, int(dim)) and int(dim) == 3 and sv.shape == (3,)
    np.testing.assert_allclose(B.T @ B, np.eye(int(dim)), atol=1e-10)
    xi = rng.normal(size=6)
    qd = m.reactionless_rates(st, xi)
    np.testing.assert_allclose(c["H_wm_tilde"] @ qd, 0, atol=1e-9)
    G, dx = np.diag([2.0, 3.0, 4.0]), rng.normal(size=3)
    qs = m.suppression_rates(st, G, dx)
    np.testing.assert_allclose(c["H_wm_tilde"] @ qs, G @ dx, atol=1e-9)
    np.testing.assert_allclose(m.superposition_rates(st, G, dx, xi), qs + qd, atol=1e-9)
    # Eq. 17: the hand turns at the commanded rate, the base does not turn.
    rate = np.array([0.0, 0.03, 0.0])
    q17 = m.task_rates(st, "hand", rate)
    still = spacearm.State(st.q, q17, base_position=st.base_position,
                           base_quaternion=st.base_quaternion)
    np.testing.assert_allclose(c["H_wm_tilde"] @ q17, 0, atol=1e-9)
    # With zero momentum the base's angular rate is zero; the hand's is `rate`.
    jb, jm = m.frame_jacobian(still, "hand")
    Hb, Hbm = c["H_b"], c["H_bm"]
    nu_b = -np.linalg.solve(Hb, Hbm @ q17)
    np.testing.assert_allclose(nu_b[3:], 0, atol=1e-9)
    np.testing.assert_allclose(jb[3:] @ nu_b + jm[3:] @ q17, rate, atol=1e-9)
    for solver, p in (("pinv", None), ("dls", 1e-9), ("adjoint", 1e6)):
        np.testing.assert_allclose(m.task_rates(st, "hand", rate, solver=solver, param=p), q17,
                                   atol=1e-6)
    batch = random_state(m, rng, n_states=70)
    Pb = m.rns_projector(batch)
    np.testing.assert_allclose(Pb[10], m.rns_projector(batch[10]), atol=0)
    with pytest.raises(ValueError, match="one state"):
        m.rns_basis(batch)


def test_free_floating_simulation_conserves_momentum(robots):
    m = robots["ets7"]
    rng = np.random.default_rng(8)
    st = random_state(m, rng)
    t, s, summary = m.simulate(st, 1.0, 1e-3, "pd", q_target=np.full(6, 0.2), kp=50.0, kd=5.0,
                               every=10)
    assert t.shape == (101,) and s["q"].shape == (101, 6) and s["momentum"].shape == (101, 6)
    # No external force: the momentum about the world origin is constant
    # (an independent check of the library's recorded drift).
    np.testing.assert_allclose(s["momentum"], np.broadcast_to(s["momentum"][0], s["momentum"].shape), atol=1e-6 * np.abs(s["momentum"]).max())
    assert summary["momentum_drift"] < 1e-6 * np.abs(s["momentum"]).max()
    _, p, _ = m.simulate(st, 0.5, 1e-3)
    assert abs(p["energy"][-1] - p["energy"][0]) < 1e-6 * abs(p["energy"][0])  # passive: conserved
    with pytest.raises(ValueError, match="unknown law"):
        m.simulate(st, 1.0, 1e-3, "magic")
    with pytest.raises(ValueError, match="one initial state"):
        m.simulate(m.zero_state(3), 1.0, 1e-3)



def test_eval_kinematic_derivative_keys(robots):
    """eval(derivatives=True) with a frame: dmomentum_dx, dbase_twist_dx,
    dframe_pose_dx, dframe_twist_dx, dgj_qd_dx are 6 x (6+n); the pose
    derivative is [J_b J_m]; along each joint the momentum's and GJ qd's
    columns equal central differences of eval's own momentum and GJ."""
    m = robots["ets7"]
    rng = np.random.default_rng(28)
    n, d = m.dof, 6 + m.dof
    q, qd = rng.uniform(-1.5, 1.5, size=n), rng.normal(size=n)
    base = {"base_velocity": [0.1, -0.2, 0.3], "base_angular_velocity": [0.2, 0.1, -0.3],
            "base_quaternion": [0.9, 0.1, -0.3, 0.2], "frame": "hand"}

    def ev(qq, derivatives=False):
        return m.eval({"q": list(qq), "qd": list(qd), **base}, derivatives=derivatives)

    rep = ev(q, True)
    for key in ["dmomentum_dx", "dbase_twist_dx", "dframe_pose_dx", "dframe_twist_dx", "dgj_qd_dx"]:
        assert rep[key].shape == (6, d), key
    np.testing.assert_allclose(rep["dframe_pose_dx"], np.hstack([rep["J_b"], rep["J_m"]]),
                               rtol=0, atol=1e-12)
    step = 1e-6
    for j in range(n):
        e = np.zeros(n)
        e[j] = step
        p, mi = ev(q + e), ev(q - e)
        dmom = (p["momentum"] - mi["momentum"]) / (2 * step)
        dgj = (p["GJ"] @ qd - mi["GJ"] @ qd) / (2 * step)
        for key, want in [("dmomentum_dx", dmom), ("dgj_qd_dx", dgj)]:
            got = rep[key][:, 6 + j]
            assert np.abs(got - want).max() <= 1e-6 * np.abs(rep[key]).max(), key


def test_derivatives_batch_and_equal_eval_and_finite_differences(robots):
    """rnea_derivatives / aba_derivatives: a batch equals its states one by
    one, the numbers equal `eval --derivatives`'s, dtau_dnu equals central
    differences of rnea along nu, and H^-1 H = I."""
    m = robots["ets7"]
    rng = np.random.default_rng(27)
    n, d, k_n = m.dof, 6 + m.dof, 3
    q, qd = rng.uniform(-1.5, 1.5, size=(k_n, n)), rng.normal(size=(k_n, n))
    quat = rng.normal(size=(k_n, 4))
    quat /= np.linalg.norm(quat, axis=1)[:, None]
    pos, vb, wb = (rng.normal(size=(k_n, 3)) for _ in range(3))

    def state(k, dnu=np.zeros(d)):
        return spacearm.State(q[k], qd[k] + dnu[6:], base_position=pos[k],
                              base_quaternion=quat[k], base_velocity=vb[k] + dnu[:3],
                              base_angular_velocity=wb[k] + dnu[3:6])

    st = spacearm.State(q, qd, base_position=pos, base_quaternion=quat, base_velocity=vb,
                        base_angular_velocity=wb)
    acc = rng.normal(size=(k_n, d))
    tau = rng.normal(size=(k_n, n))
    g = (0.0, 0.0, -9.81)
    dx, dnu, h = m.rnea_derivatives(st, acc, gravity=g)
    fx, fnu, minv = m.aba_derivatives(st, tau, gravity=g)
    assert dx.shape == (k_n, d, d) and minv.shape == (k_n, d, d)
    np.testing.assert_allclose(h, m.crba(st), rtol=0, atol=1e-12)
    for k in range(k_n):
        np.testing.assert_allclose(minv[k] @ h[k], np.eye(d), atol=1e-9)
        one = m.rnea_derivatives(state(k), acc[k], gravity=g)
        np.testing.assert_array_equal(one[0], dx[k])
        rep = m.eval({"q": q[k].tolist(), "qd": qd[k].tolist(),
                      "base_position": pos[k].tolist(), "base_quaternion": quat[k].tolist(),
                      "base_velocity": vb[k].tolist(), "base_angular_velocity": wb[k].tolist(),
                      "base_acceleration": acc[k][:3].tolist(),
                      "base_angular_acceleration": acc[k][3:6].tolist(),
                      "qdd": acc[k][6:].tolist(), "tau": tau[k].tolist(), "gravity": list(g)},
                     derivatives=True)
        for key, want in [("drne_dx", dx), ("drne_dnu", dnu), ("dfd_dx", fx),
                          ("dfd_dnu", fnu), ("dfd_dtau", minv)]:
            np.testing.assert_allclose(rep[key], want[k], rtol=0, atol=1e-12 * np.abs(want[k]).max())
        step = 1e-6
        fd = np.empty((d, d))
        for j in range(d):
            e = np.zeros(d)
            e[j] = step
            fd[:, j] = (m.rnea(state(k, e), acc[k], gravity=g)
                        - m.rnea(state(k, -e), acc[k], gravity=g)) / (2 * step)
        assert np.abs(fd - dnu[k]).max() <= 1e-6 * np.abs(fd).max()
