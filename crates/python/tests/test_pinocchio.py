"""spacearm against Pinocchio (pin 4.1, free-flyer root) on the shipped
robots and on robots of example-robot-data: H, c, inverse and forward
dynamics, the centre of mass, frame poses and Jacobians, within 1e-10
(relative to the size of each quantity). Pinocchio's results are converted
to the SpaceDyn convention by tests/oracle/generate.py (the Rust oracle
tests use the same converter)."""

import sys

import numpy as np
import pytest

import spacearm
from conftest import ROBOTS, ROOT, SHIPPED, need

TOL = 1e-10


@pytest.fixture(scope="module")
def oracle():
    try:
        import pinocchio  # noqa: F401
    except ImportError as e:
        need("Pinocchio (pip install pin==4.1.0)", str(e))
    sys.path.insert(0, str(ROOT / "tests" / "oracle"))
    import corpus
    import generate
    return generate, corpus


def close(ours, ref, what, scale=None):
    ours, ref = np.asarray(ours), np.asarray(ref)
    s = max(1.0, float(np.abs(ref).max())) if scale is None else scale
    err = float(np.abs(ours - ref).max()) / s
    assert err <= TOL, f"{what}: max relative error {err:.3e} > {TOL:g}"


def check_robot(model, rob, quat_to_rot, rng, cases=3):
    assert model.joint_names == rob.joint_names
    n = model.dof
    for k in range(cases):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        r_b = rng.uniform(-1, 1, 3)
        q = rng.uniform(-1.5, 1.5, n)
        nu = rng.uniform(-1, 1, 6 + n)
        nudot = rng.uniform(-1, 1, 6 + n)
        tau = rng.uniform(-5, 5, n)
        g = np.array([0.0, 0.0, -9.81]) if k % 2 else np.zeros(3)
        rob.set_gravity(g)
        R = quat_to_rot(*quat)
        qp = rob.q_pin(r_b, quat, q)
        st = spacearm.State(q, nu[6:], base_position=r_b, base_quaternion=quat,
                            base_velocity=nu[:3], base_angular_velocity=nu[3:6])
        H = rob.H(qp, R)
        close(model.crba(st), H, "H")
        close(model.nonlinear_effects(st, g), rob.rne(qp, R, nu, np.zeros(6 + n)), "c")
        close(model.rnea(st, nudot, g), rob.rne(qp, R, nu, nudot), "rne")
        if np.linalg.eigvalsh(H)[0] > 1e-8 * np.abs(H).max():
            fd = rob.fd(qp, R, nu, tau)
            close(model.aba(st, tau, g), fd, "fd", scale=max(1.0, float(np.abs(fd).max())))
        import pinocchio as pin
        close(model.center_of_mass(st), pin.centerOfMass(rob.model, rob.data, qp), "com")
        kin = rob.frames_kin(qp, R, nu, nudot)
        for name in rob.link_names:
            p, rot = model.frame_pose(st, name)
            close(p, kin[name]["position"], f"position of {name}")
            close(rot, kin[name]["rotation"], f"rotation of {name}")
            jb, jm = model.frame_jacobian(st, name)
            close(np.hstack([jb, jm]), kin[name]["J"], f"J of {name}")


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_robots_match_pinocchio(oracle, name):
    generate, _ = oracle
    path = str(ROBOTS / f"{name}.urdf")
    rob = generate.Robot(path)
    model = spacearm.Model.from_urdf(path)
    check_robot(model, rob, generate.quat_to_rot, np.random.default_rng(11))


def test_batches_match_pinocchio_state_by_state(oracle):
    generate, _ = oracle
    path = str(ROBOTS / "iiwa7.urdf")
    rob = generate.Robot(path)
    model = spacearm.Model.from_urdf(path)
    rng = np.random.default_rng(5)
    N, n = 80, model.dof
    quat = rng.normal(size=(N, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    st = spacearm.State(rng.uniform(-1, 1, (N, n)), rng.normal(size=(N, n)),
                        base_position=rng.normal(size=(N, 3)), base_quaternion=quat,
                        base_velocity=rng.normal(size=(N, 3)),
                        base_angular_velocity=rng.normal(size=(N, 3)))
    H = model.crba(st)
    tau = rng.normal(size=(N, n))
    fd = model.aba(st, tau)
    rob.set_gravity(np.zeros(3))
    for k in range(0, N, 7):
        R = generate.quat_to_rot(*quat[k])
        qp = rob.q_pin(st.base_position[k], quat[k], st.q[k])
        close(H[k], rob.H(qp, R), f"H of state {k}")
        close(fd[k], rob.fd(qp, R, st.nu[k], tau[k]), f"fd of state {k}")


EXAMPLE_ROBOTS = ["panda", "ur10", "kinova", "talos_arm", "baxter"]


def test_example_robot_data_robots_match_pinocchio(oracle):
    """Robots of example-robot-data 6.0.0 that Pinocchio loads with one-DOF
    joints (a fixed list of families, the files found in the package)."""
    generate, corpus = oracle
    urdfs = corpus.corpus_urdfs()
    if urdfs is None:
        need("example-robot-data (pip install example-robot-data==6.0.0)", "not installed")
    picked = [u for u in urdfs if any(f"/{fam}" in u for fam in EXAMPLE_ROBOTS)]
    tried = []
    rng = np.random.default_rng(3)
    for path in picked:
        try:
            rob = corpus.CorpusRobot(path)
        except Exception:  # Pinocchio does not load it, or a multi-DOF joint
            continue
        try:
            model = spacearm.Model.from_urdf(path)
        except spacearm.ModelError:
            continue  # e.g. mesh-only inertials we refuse; the Rust corpus test covers them
        if model.joint_names != rob.joint_names:
            continue
        check_robot(model, rob, generate.quat_to_rot, rng, cases=2)
        tried.append(path)
    assert len(tried) >= 3, f"too few example-robot-data robots compared: {tried}"
