#!/usr/bin/env python3
"""Oracle fixtures for spacearm, computed with Pinocchio and converted to the
SpaceDyn convention used by the Rust crates.

    pip install pin==4.1.0 numpy
    python3 tests/oracle/generate.py

Writes tests/oracle/fixtures/<robot>.json for every robot in robots/*.urdf
listed in ROBOTS and for the seeded random trees (tests/oracle/random_trees/,
regenerated first by random_trees.py), and tests/oracle/chains/chain_<n>.json
(H, c, rne, fd only) for the serial chains of CHAINS joints (their URDFs
written there first by benches/chain_urdf.py). `generate.py chains` writes
the chains only. See tests/oracle/README.md for the
conventions and the conversion formulas. The script checks itself and stops
with an AssertionError if any check fails.
"""

import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import random_trees  # noqa: E402

ROBOTS = ["ets7", "planar_2link", "dual_arm", "ur5", "iiwa7"]
N_CASES = 8
SEED = 12345
# Serial chains long enough for the tiled CRBA paths (chains of 12 joints or
# more), with fewer cases and no per-frame data (a 96-joint chain has 97
# frames).
CHAINS = [12, 24, 48, 96]
N_CHAIN_CASES = 3
CHAIN_SEED = 777


# ----------------------------------------------------------------- helpers

def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def quat_to_rot(w, x, y, z):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def rot_to_quat(R):
    q = pin.Quaternion(R)
    return np.array([q.w, q.x, q.y, q.z])


def close(a, b, tol, what, rel=True):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    scale = max(1.0, float(np.max(np.abs(b)))) if rel else 1.0
    err = float(np.max(np.abs(a - b))) if a.size else 0.0
    assert err <= tol * scale, f"{what}: error {err:.3e} > {tol:.1e} * {scale:.3e}"
    return err


def parse_urdf(path):
    root = ET.parse(path).getroot()
    links = [l.get("name") for l in root.findall("link")]
    joints = {}
    for j in root.findall("joint"):
        lim = j.find("limit")
        lo = hi = None
        if lim is not None and lim.get("lower") is not None:
            lo = float(lim.get("lower"))
            hi = float(lim.get("upper"))
        joints[j.get("name")] = dict(type=j.get("type"), lower=lo, upper=hi)
    return links, joints


class Robot:
    """A Pinocchio free-flyer model plus the maps between the two conventions."""

    def __init__(self, urdf_path):
        self.path = urdf_path
        self.model = pin.buildModelFromUrdf(urdf_path, pin.JointModelFreeFlyer())
        self.data = self.model.createData()
        self.link_names, self.urdf_joints = parse_urdf(urdf_path)
        m = self.model
        assert m.names[1] == "root_joint" and m.joints[1].nq == 7 and m.joints[1].nv == 6
        self.n = m.nv - 6
        self.joint_names = []
        self.joint_slots = []  # (idx_q, nq, idx_v) per actuated joint, our index = idx_v - 6
        for j in range(2, m.njoints):
            jm = m.joints[j]
            assert jm.nv == 1, f"joint {m.names[j]} has nv = {jm.nv}"
            assert jm.idx_v - 6 == len(self.joint_names)
            self.joint_names.append(m.names[j])
            self.joint_slots.append((jm.idx_q, jm.nq, jm.idx_v))
            t = self.urdf_joints[m.names[j]]["type"]
            assert (jm.nq == 2) == (t == "continuous"), (m.names[j], t, jm.nq)
        assert len(self.joint_names) == self.n
        self.frame_ids = {}
        for name in self.link_names:
            assert m.existFrame(name, pin.FrameType.BODY), f"no BODY frame {name}"
            self.frame_ids[name] = m.getFrameId(name, pin.FrameType.BODY)

    # ours -> pinocchio
    def q_pin(self, r_b, quat_wxyz, q):
        qp = np.zeros(self.model.nq)
        qp[0:3] = r_b
        w, x, y, z = quat_wxyz
        qp[3:7] = [x, y, z, w]
        for k, (iq, nq, _) in enumerate(self.joint_slots):
            if nq == 1:
                qp[iq] = q[k]
            else:  # continuous joint: [cos, sin]
                qp[iq] = np.cos(q[k])
                qp[iq + 1] = np.sin(q[k])
        return qp

    def S(self, R):
        S = np.eye(6 + self.n)
        S[0:3, 0:3] = R.T
        S[3:6, 3:6] = R.T
        return S

    @staticmethod
    def sdot_nu(R, nu, n):
        """Pinocchio's free-flyer acceleration at nudot = 0: [-w_l x v_l; 0; 0]."""
        out = np.zeros(6 + n)
        out[0:3] = -np.cross(R.T @ nu[3:6], R.T @ nu[0:3])
        return out

    def set_gravity(self, g):
        self.model.gravity.linear = np.asarray(g, dtype=float)
        close(self.model.gravity.linear, g, 0, "gravity set", rel=False)

    def mass_matrix(self, qp):
        M = np.array(pin.crba(self.model, self.data, qp))
        M = np.triu(M) + np.triu(M, 1).T
        return M

    def H(self, qp, R):
        S = self.S(R)
        return S.T @ self.mass_matrix(qp) @ S

    def rne(self, qp, R, nu, nudot):
        """[F_b; T_b; tau] (world force, world torque about the base origin)."""
        S = self.S(R)
        a_pin = S @ nudot + self.sdot_nu(R, nu, self.n)
        return S.T @ np.array(pin.rnea(self.model, self.data, qp, S @ nu, a_pin))

    def fd(self, qp, R, nu, tau):
        S = self.S(R)
        v_pin = S @ nu
        a = np.array(pin.aba(self.model, self.data, qp, v_pin, np.concatenate([np.zeros(6), tau])))
        wl, vl = v_pin[3:6], v_pin[0:3]
        out = np.empty(6 + self.n)
        out[0:3] = R @ (a[0:3] + np.cross(wl, vl))
        out[3:6] = R @ a[3:6]
        out[6:] = a[6:]
        return out

    def frames_kin(self, qp, R, nu, nudot):
        """Per frame: position, rotation, J (6 x (6+n), ours), velocity, acceleration."""
        m, d = self.model, self.data
        S = self.S(R)
        v_pin = S @ nu
        a_pin = S @ nudot + self.sdot_nu(R, nu, self.n)
        pin.forwardKinematics(m, d, qp, v_pin, a_pin)
        pin.computeJointJacobians(m, d, qp)
        pin.updateFramePlacements(m, d)
        LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        out = {}
        for name, fid in self.frame_ids.items():
            Jp = np.array(pin.getFrameJacobian(m, d, fid, LWA))
            out[name] = dict(
                position=np.array(d.oMf[fid].translation),
                rotation=np.array(d.oMf[fid].rotation),
                J=Jp @ S,
                velocity=np.array(pin.getFrameVelocity(m, d, fid, LWA).vector),
                acceleration=np.array(pin.getFrameClassicalAcceleration(m, d, fid, LWA).vector),
            )
        return out


def propagate(r_b, R, q, nu, nudot, h, n):
    """Second-order Taylor propagation of OUR state by time h (for finite differences)."""
    r = r_b + h * nu[0:3] + 0.5 * h * h * nudot[0:3]
    Rh = pin.exp3(h * nu[3:6] + 0.5 * h * h * nudot[3:6]) @ R
    qh = q + h * nu[6:] + 0.5 * h * h * nudot[6:]
    return r, Rh, qh, nu + h * nudot


# ------------------------------------------- independent URDF forward model

def rpy_to_rot(r, p, y):
    """URDF fixed-axis roll-pitch-yaw: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _floats(s, default):
    return np.array([float(x) for x in s.split()]) if s is not None else np.array(default, dtype=float)


def _origin(el):
    o = el.find("origin") if el is not None else None
    if o is None:
        return np.zeros(3), np.eye(3)
    return _floats(o.get("xyz"), [0, 0, 0]), rpy_to_rot(*_floats(o.get("rpy"), [0, 0, 0]))


def urdf_forward(path, r_b, R_b, q_by_name):
    """World poses of all links and the locked-system quantities, straight from the
    XML with numpy only (no Pinocchio): an independent check of the URDF parsing.
    Returns ({link: (p, R)}, total_mass, com, H_b)."""
    root = ET.parse(path).getroot()
    inertial = {}
    for l in root.findall("link"):
        ine = l.find("inertial")
        if ine is None or ine.find("mass") is None:
            continue
        xyz, Rin = _origin(ine)
        a = {k: float(ine.find("inertia").get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        I = np.array([[a["ixx"], a["ixy"], a["ixz"]], [a["ixy"], a["iyy"], a["iyz"]], [a["ixz"], a["iyz"], a["izz"]]])
        inertial[l.get("name")] = (float(ine.find("mass").get("value")), xyz, Rin @ I @ Rin.T)
    by_parent = {}
    children = set()
    for j in root.findall("joint"):
        by_parent.setdefault(j.find("parent").get("link"), []).append(j)
        children.add(j.find("child").get("link"))
    (base,) = [l.get("name") for l in root.findall("link") if l.get("name") not in children]
    poses = {base: (np.asarray(r_b, float), np.asarray(R_b, float))}
    stack = [base]
    while stack:
        parent = stack.pop()
        p0, R0 = poses[parent]
        for j in by_parent.get(parent, []):
            xyz, Ro = _origin(j)
            p, R = p0 + R0 @ xyz, R0 @ Ro
            t = j.get("type")
            if t != "fixed":
                axis = _floats(j.find("axis").get("xyz") if j.find("axis") is not None else None, [1, 0, 0])
                axis = axis / np.linalg.norm(axis)
                qj = q_by_name[j.get("name")]
                if t == "prismatic":
                    p = p + R @ (axis * qj)
                else:
                    R = R @ pin.exp3(axis * qj)
            child = j.find("child").get("link")
            poses[child] = (p, R)
            stack.append(child)
    M = 0.0
    mc = np.zeros(3)
    for name, (m, xyz, _) in inertial.items():
        p, R = poses[name]
        M += m
        mc += m * (p + R @ xyz)
    com = mc / M
    Hb = np.zeros((6, 6))
    Hb[0:3, 0:3] = M * np.eye(3)
    Hb[0:3, 3:6] = -M * skew(com - r_b)
    Hb[3:6, 0:3] = M * skew(com - r_b)
    for name, (m, xyz, I) in inertial.items():
        p, R = poses[name]
        dd = p + R @ xyz - r_b
        Hb[3:6, 3:6] += R @ I @ R.T - m * skew(dd) @ skew(dd)
    return poses, M, com, Hb


# ----------------------------------------------------------------- one case

def motion_fields(q, nu, nudot, tau, g):
    """The case's q, nu = [v_b; w_b; qd], nudot = [a_b; dw_b; qdd] (world
    frame), joint torques and gravity, under their fixture keys, in order."""
    return dict(
        q=q.tolist(),
        base_velocity=nu[0:3].tolist(),
        base_angular_velocity=nu[3:6].tolist(),
        qd=nu[6:].tolist(),
        base_acceleration=nudot[0:3].tolist(),
        base_angular_acceleration=nudot[3:6].tolist(),
        qdd=nudot[6:].tolist(),
        tau=tau.tolist(),
        gravity=g.tolist(),
    )


def make_case(rob, rng, k):
    n = rob.n
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    r_b = rng.uniform(-1, 1, size=3)
    q = np.empty(n)
    for i, name in enumerate(rob.joint_names):
        uj = rob.urdf_joints[name]
        if uj["type"] == "continuous":
            lo, hi = -np.pi, np.pi
        elif uj["type"] == "prismatic":
            lo, hi = uj["lower"], uj["upper"]
        else:
            lo, hi = max(uj["lower"], -np.pi), min(uj["upper"], np.pi)
        q[i] = rng.uniform(lo, hi)
    nu = rng.uniform(-1, 1, size=6 + n)
    nudot = rng.uniform(-1, 1, size=6 + n)
    tau = rng.uniform(-5, 5, size=n)
    if k % 2 == 0:
        g = np.zeros(3)
    elif k % 4 == 1:
        g = np.array([0.0, 0.0, -9.81])
    else:
        g = rng.uniform(-10, 10, size=3)
    rob.set_gravity(g)

    R = quat_to_rot(*quat)
    qp = rob.q_pin(r_b, quat, q)
    m, d = rob.model, rob.data

    # the root joint's placement is the base frame
    pin.forwardKinematics(m, d, qp)
    close(d.oMi[1].rotation, R, 1e-14, "base rotation")
    close(d.oMi[1].translation, r_b, 1e-14, "base position")

    H = rob.H(qp, R)
    close(H, H.T, 1e-12, "H symmetric")
    assert np.all(np.linalg.eigvalsh(H) > 0), "H not positive definite"

    # independent check of the URDF interpretation (numpy-only forward model)
    poses, M_x, com_x, Hb_x = urdf_forward(rob.path, r_b, R, dict(zip(rob.joint_names, q)))
    close(M_x, pin.computeTotalMass(m), 1e-12, "total mass (XML)")
    close(com_x, pin.centerOfMass(m, d, qp), 1e-12, "com (XML)")
    close(Hb_x, H[0:6, 0:6], 1e-11, "H_b (XML)")
    c = rob.rne(qp, R, nu, np.zeros(6 + n))
    rne = rob.rne(qp, R, nu, nudot)
    close(rne, H @ nudot + c, 1e-9, "rne == H nudot + c")
    fd = rob.fd(qp, R, nu, tau)
    close(rob.rne(qp, R, nu, fd), np.concatenate([np.zeros(6), tau]), 1e-9, "rne(fd) == [0; tau]")
    close(H @ fd + c, np.concatenate([np.zeros(6), tau]), 1e-9, "H fd + c == [0; tau]")

    total_mass = float(pin.computeTotalMass(m))
    hg = pin.computeCentroidalMomentum(m, d, qp, rob.S(R) @ nu)
    com = np.array(d.com[0])
    P = np.array(hg.linear)
    L_com = np.array(hg.angular)
    L_base = L_com + np.cross(com - r_b, P)
    momentum = np.concatenate([P, L_base])
    close(momentum, H[0:6, :] @ nu, 1e-10, "momentum == H[0:6,:] nu")
    close(pin.centerOfMass(m, d, qp), com, 1e-14, "com")
    ke = float(pin.computeKineticEnergy(m, d, qp, rob.S(R) @ nu))
    close(ke, 0.5 * nu @ H @ nu, 1e-10, "kinetic energy")

    # Newton-Euler about the moving base origin, by central differences:
    #   F_b = dP/dt - m g,   T_b = dL_b/dt + v_b x P - (com - r_b) x m g
    h = 1e-5
    mom = []
    for s in (h, -h):
        r2, R2, q2, nu2 = propagate(r_b, R, q, nu, nudot, s, n)
        qp2 = rob.q_pin(r2, rot_to_quat(R2), q2)
        mom.append(rob.H(qp2, R2)[0:6, :] @ nu2)
    dmom = (mom[0] - mom[1]) / (2 * h)
    wrench = np.concatenate([dmom[0:3] - total_mass * g,
                             dmom[3:6] + np.cross(nu[0:3], P) - np.cross(com - r_b, total_mass * g)])
    close(rne[0:6], wrench, 1e-6, "base wrench == momentum rate (finite differences)")

    kin = rob.frames_kin(qp, R, nu, nudot)
    kin0 = rob.frames_kin(qp, R, nu, np.zeros(6 + n))
    kin_pm = []
    for s in (h, -h):
        r2, R2, q2, nu2 = propagate(r_b, R, q, nu, nudot, s, n)
        kin_pm.append((rob.frames_kin(rob.q_pin(r2, rot_to_quat(R2), q2), R2, nu2, np.zeros(6 + n)), nu2))
    Hb = H[0:6, 0:6]
    Hbm = H[0:6, 6:]
    frames = {}
    for name in rob.link_names:
        f, f0 = kin[name], kin0[name]
        J = f["J"]
        Jb, Jm = J[:, 0:6], J[:, 6:]
        Jb_expect = np.eye(6)
        Jb_expect[0:3, 3:6] = -skew(f["position"] - r_b)
        close(Jb, Jb_expect, 1e-12, f"{name}: J_b structure")
        close(f["velocity"], J @ nu, 1e-12, f"{name}: velocity == J nu")
        close(f["acceleration"], J @ nudot + f0["acceleration"], 1e-11, f"{name}: acc == J nudot + bias")
        close(f0["velocity"], f["velocity"], 0, f"{name}: velocity independent of nudot", rel=False)
        # finite differences in OUR convention: position -> velocity, velocity -> acceleration
        (kp, nup), (km, num) = kin_pm
        dp = (kp[name]["position"] - km[name]["position"]) / (2 * h)
        close(dp, f["velocity"][0:3], 1e-7, f"{name}: dp/dt (finite differences)")
        Rp, Rm = kp[name]["rotation"], km[name]["rotation"]
        w_fd = pin.log3(Rp @ Rm.T) / (2 * h)
        close(w_fd, f["velocity"][3:6], 1e-7, f"{name}: omega (finite differences)")
        dv = (kp[name]["J"] @ nup - km[name]["J"] @ num) / (2 * h)
        close(dv, f["acceleration"], 1e-6, f"{name}: acceleration (finite differences)")
        close(f["position"], poses[name][0], 1e-12, f"{name}: position (XML)")
        close(f["rotation"], poses[name][1], 1e-12, f"{name}: rotation (XML)")
        GJ = Jm - Jb @ np.linalg.solve(Hb, Hbm)
        frames[name] = dict(
            position=f["position"].tolist(),
            rotation=f["rotation"].tolist(),
            J_b=Jb.tolist(),
            J_m=Jm.tolist(),
            GJ=GJ.tolist(),
            velocity=f["velocity"].tolist(),
            acceleration=f["acceleration"].tolist(),
            bias_acceleration=f0["acceleration"].tolist(),
        )

    # GJ check: with zero base wrench and zero initial momentum, base reaction
    # nu_b = -Hb^-1 Hbm qd gives frame velocity GJ qd.
    qd = nu[6:]
    nu_free = np.concatenate([-np.linalg.solve(Hb, Hbm @ qd), qd])
    for name in rob.link_names:
        close(kin[name]["J"] @ nu_free, np.array(frames[name]["GJ"]) @ qd, 1e-10, f"{name}: GJ")

    return dict(
        base_position=r_b.tolist(),
        base_quaternion=quat.tolist(),
        base_rotation=R.tolist(),
        **motion_fields(q, nu, nudot, tau, g),
        total_mass=total_mass,
        com=com.tolist(),
        H=H.tolist(),
        c=c.tolist(),
        rne=rne.tolist(),
        fd=fd.tolist(),
        momentum=momentum.tolist(),
        momentum_com=np.concatenate([P, L_com]).tolist(),
        kinetic_energy=ke,
        frames=frames,
    )


def make_fixture(name, urdf_rel, index):
    rob = Robot(os.path.join(ROOT, urdf_rel))
    rng = np.random.default_rng(SEED + index)
    cases = [make_case(rob, rng, k) for k in range(N_CASES)]
    fx = dict(
        robot=name,
        urdf=urdf_rel,
        pinocchio_version=pin.__version__,
        joint_names=rob.joint_names,
        frame_names=rob.link_names,
        cases=cases,
    )
    out_dir = os.path.join(HERE, "fixtures")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, f"{name}.json"), "w") as fh:
        json.dump(fx, fh, indent=1)
        fh.write("\n")
    print(f"{name}: dof {rob.n}, mass {cases[0]['total_mass']:.10g} kg, "
          f"joints {rob.joint_names}")
    return fx


def make_chain_case(rob, rng, k):
    """One random state of a serial chain: H, c, rne and fd (with the
    self-checks of make_case that concern them)."""
    n = rob.n
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    r_b = rng.uniform(-1, 1, size=3)
    q = np.array([rng.uniform(max(rob.urdf_joints[j]["lower"], -np.pi), min(rob.urdf_joints[j]["upper"], np.pi))
                  for j in rob.joint_names])
    nu = rng.uniform(-1, 1, size=6 + n)
    nudot = rng.uniform(-1, 1, size=6 + n)
    tau = rng.uniform(-5, 5, size=n)
    g = [np.zeros(3), np.array([0.0, 0.0, -9.81]), rng.uniform(-10, 10, size=3)][k % 3]
    rob.set_gravity(g)
    R = quat_to_rot(*quat)
    qp = rob.q_pin(r_b, quat, q)
    H = rob.H(qp, R)
    assert np.all(np.linalg.eigvalsh(H) > 0), "H not positive definite"
    _, M_x, _, Hb_x = urdf_forward(rob.path, r_b, R, dict(zip(rob.joint_names, q)))
    close(M_x, pin.computeTotalMass(rob.model), 1e-12, "total mass (XML)")
    close(Hb_x, H[0:6, 0:6], 1e-11, "H_b (XML)")
    c = rob.rne(qp, R, nu, np.zeros(6 + n))
    rne = rob.rne(qp, R, nu, nudot)
    close(rne, H @ nudot + c, 1e-9, "rne == H nudot + c")
    fd = rob.fd(qp, R, nu, tau)
    close(H @ fd + c, np.concatenate([np.zeros(6), tau]), 1e-9, "H fd + c == [0; tau]")
    return dict(
        base_position=r_b.tolist(),
        base_quaternion=quat.tolist(),
        **motion_fields(q, nu, nudot, tau, g),
        H_condition=float(np.linalg.cond(H)),
        H=H.tolist(),
        c=c.tolist(),
        rne=rne.tolist(),
        fd=fd.tolist(),
    )


def make_chains():
    import subprocess

    out_dir = os.path.join(HERE, "chains")
    os.makedirs(out_dir, exist_ok=True)
    for n in CHAINS:
        urdf_rel = f"tests/oracle/chains/chain_{n}.urdf"
        text = subprocess.run([sys.executable, os.path.join(ROOT, "benches", "chain_urdf.py"), str(n)],
                              check=True, capture_output=True, text=True).stdout
        with open(os.path.join(ROOT, urdf_rel), "w") as fh:
            fh.write(text)
        rob = Robot(os.path.join(ROOT, urdf_rel))
        assert rob.n == n
        rng = np.random.default_rng(CHAIN_SEED + n)
        cases = [make_chain_case(rob, rng, k) for k in range(N_CHAIN_CASES)]
        fx = dict(robot=f"chain_{n}", urdf=urdf_rel, pinocchio_version=pin.__version__,
                  joint_names=rob.joint_names, cases=cases)
        with open(os.path.join(out_dir, f"chain_{n}.json"), "w") as fh:
            json.dump(fx, fh)
            fh.write("\n")
        conds = ", ".join(f"{c['H_condition']:.2e}" for c in cases)
        print(f"chain_{n}: dof {n}, H condition {conds}")


def main():
    if sys.argv[1:] == ["chains"]:
        make_chains()
        return
    make_chains()
    random_trees.write_all()
    jobs = [(r, f"robots/{r}.urdf") for r in ROBOTS]
    jobs += [(f"tree_{k}", f"tests/oracle/random_trees/tree_{k}.urdf") for k in range(random_trees.N_TREES)]
    for index, (name, rel) in enumerate(jobs):
        make_fixture(name, rel, index)


if __name__ == "__main__":
    main()
