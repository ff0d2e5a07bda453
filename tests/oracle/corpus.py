#!/usr/bin/env python3
"""Live Pinocchio references for the URDF corpus test (tests/corpus_pinocchio.rs).

    python tests/oracle/corpus.py OUT_DIR

Finds every URDF of the installed `example-robot-data` package, loads each
with `pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())` (free-flyer
at the root link), and for each one Pinocchio loads writes
OUT_DIR/<k>.json: random states and Pinocchio's H, c, rne, fd, momentum,
frame poses and Jacobians J_b, J_m, GJ, converted to our (SpaceDyn)
convention with the Robot class of generate.py (tests/oracle/README.md),
and one more case (`armature_cases`) with a joint armature set by name
(`armature`, Pinocchio's model.armature).
OUT_DIR/index.json lists every URDF found: {urdf, loaded, reason, fixture}.
Exit status 3 if the package is not installed.
"""

import importlib.metadata as md
import json
import os
import sys

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from generate import Robot, motion_fields, quat_to_rot  # noqa: E402

N_CASES = 2
SEED = 777


def corpus_urdfs():
    try:
        files = md.files("example-robot-data") or []
    except md.PackageNotFoundError:
        return None
    return sorted(str(f.locate()) for f in files if str(f).endswith(".urdf"))


class CorpusRobot(Robot):
    """generate.Robot with joint data read from Pinocchio rather than the XML
    (the corpus files need not parse with ElementTree)."""

    def __init__(self, urdf_path):
        self.path = urdf_path
        self.model = pin.buildModelFromUrdf(urdf_path, pin.JointModelFreeFlyer())
        self.data = self.model.createData()
        m = self.model
        assert m.names[1] == "root_joint" and m.joints[1].nv == 6
        self.n = m.nv - 6
        self.joint_names, self.joint_slots = [], []
        for j in range(2, m.njoints):
            jm = m.joints[j]
            assert jm.nv == 1, f"joint {m.names[j]} has nv = {jm.nv}"
            self.joint_names.append(m.names[j])
            self.joint_slots.append((jm.idx_q, jm.nq, jm.idx_v))
        self.link_names = [f.name for f in m.frames if f.type == pin.FrameType.BODY]
        self.frame_ids = {n: m.getFrameId(n, pin.FrameType.BODY) for n in self.link_names}


def make_case(rob, rng, k):
    m = rob.model
    n = rob.n
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    r_b = rng.uniform(-1, 1, size=3)
    q = np.empty(n)
    for i, (iq, nq, iv) in enumerate(rob.joint_slots):
        lo, hi = m.lowerPositionLimit[iq], m.upperPositionLimit[iq]
        if nq == 2 or not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
            lo, hi = -np.pi, np.pi
        q[i] = rng.uniform(max(lo, -np.pi), min(hi, np.pi)) if hi > lo else lo
    nu = rng.uniform(-1, 1, size=6 + n)
    nudot = rng.uniform(-1, 1, size=6 + n)
    tau = rng.uniform(-5, 5, size=n)
    g = np.zeros(3) if k % 2 == 0 else np.array([0.0, 0.0, -9.81])
    rob.set_gravity(g)
    R = quat_to_rot(*quat)
    qp = rob.q_pin(r_b, quat, q)
    H = rob.H(qp, R)
    c = rob.rne(qp, R, nu, np.zeros(6 + n))
    rne = rob.rne(qp, R, nu, nudot)
    ev = np.linalg.eigvalsh(H)
    cond = float(ev[-1] / ev[0]) if ev[0] > 0 else float("inf")
    # A link inertia with a negative principal moment can make H indefinite
    # (tiago's antenna links): Pinocchio's ABA still computes fd.
    indefinite = bool(ev[0] < -1e-9 * np.abs(ev).max())
    fd = rob.fd(qp, R, nu, tau)
    kin = rob.frames_kin(qp, R, nu, nudot)
    Hb, Hbm = H[0:6, 0:6], H[0:6, 6:]
    hb_ok = np.linalg.eigvalsh(Hb)[0] > 1e-12 * max(1.0, np.abs(Hb).max())
    frames = {}
    for name in rob.link_names:
        J = kin[name]["J"]
        Jb, Jm = J[:, 0:6], J[:, 6:]
        fr = dict(
            position=kin[name]["position"].tolist(),
            rotation=kin[name]["rotation"].tolist(),
            J_b=Jb.tolist(),
            J_m=Jm.tolist(),
        )
        if hb_ok:
            fr["GJ"] = (Jm - Jb @ np.linalg.solve(Hb, Hbm)).tolist()
        frames[name] = fr
    return dict(
        base_position=r_b.tolist(),
        base_quaternion=quat.tolist(),
        **motion_fields(q, nu, nudot, tau, g),
        total_mass=float(pin.computeTotalMass(m)),
        com=np.array(pin.centerOfMass(m, rob.data, qp)).tolist(),
        H=H.tolist(),
        H_condition=cond if np.isfinite(cond) else None,
        H_indefinite=indefinite,
        c=c.tolist(),
        rne=rne.tolist(),
        fd=fd.tolist() if np.all(np.isfinite(fd)) else None,
        momentum=(H[0:6, :] @ nu).tolist(),
        frames=frames,
    )


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    urdfs = corpus_urdfs()
    if urdfs is None:
        print("example-robot-data is not installed", file=sys.stderr)
        sys.exit(3)
    index = []
    for k, path in enumerate(urdfs):
        entry = dict(urdf=path, loaded=False, reason=None, fixture=None)
        try:
            rob = CorpusRobot(path)
        except Exception as e:  # Pinocchio refuses it: not part of the corpus
            entry["reason"] = " ".join(str(e).split())[:300]
            index.append(entry)
            continue
        rng = np.random.default_rng(SEED + k)
        cases = [make_case(rob, rng, c) for c in range(N_CASES)]
        # The same robot with a joint armature (Pinocchio's model.armature,
        # by joint name): one more case, with gravity.
        armature = {n: 0.05 * (1 + i % 4) for i, n in enumerate(rob.joint_names)}
        arm = np.zeros(rob.model.nv)
        for (iq, nq, iv), n in zip(rob.joint_slots, rob.joint_names):
            arm[iv] = armature[n]
        rob.model.armature = arm
        armature_cases = [make_case(rob, rng, 1)]
        fx = dict(urdf=path, joint_names=rob.joint_names, frame_names=rob.link_names, cases=cases,
                  armature=armature, armature_cases=armature_cases,
                  pinocchio_version=pin.__version__)
        name = f"{k:03d}.json"
        with open(os.path.join(out, name), "w") as fh:
            json.dump(fx, fh, allow_nan=False)
        entry.update(loaded=True, fixture=name)
        index.append(entry)
    with open(os.path.join(out, "index.json"), "w") as fh:
        json.dump(dict(package_version=md.version("example-robot-data"),
                       pinocchio_version=pin.__version__, robots=index), fh, indent=1)
    print(f"{sum(e['loaded'] for e in index)} of {len(index)} URDFs loaded by Pinocchio")


if __name__ == "__main__":
    main()
