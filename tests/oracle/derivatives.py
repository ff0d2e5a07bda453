#!/usr/bin/env python3
"""Live Pinocchio references for the derivative test (tests/derivatives_pinocchio.rs).

    python tests/oracle/derivatives.py OUT_DIR [--corpus] URDF...

For each URDF (free-flyer at the root link, as tests/oracle/corpus.py loads
it) writes OUT_DIR/<k>.json: random states with large velocities and
Pinocchio's computeRNEADerivatives / computeABADerivatives converted to our
tangent convention by the formulas of docs/CONVENTIONS.md (Derivatives):
drne_dx, drne_dnu, H, dfd_dx, dfd_dnu, dfd_dtau, rows and columns in H's
order with Pinocchio's joint order (the test maps joints by name), and
getFrameVelocityDerivatives of the last link's frame that a joint carries (dframe_twist_dx,
frame_jacobian, 6 × (6+n)).
With --corpus, every URDF of the installed example-robot-data follows
the ones named.
OUT_DIR/index.json lists {urdf, loaded, reason, fixture} per URDF.
"""

import json
import os
import sys

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from corpus import CorpusRobot, corpus_urdfs  # noqa: E402
from generate import motion_fields, quat_to_rot, skew  # noqa: E402

N_CASES = 2
SEED = 2718


def sym_upper(a):
    """The symmetric matrix of a's upper triangle (Pinocchio fills only it)."""
    a = np.array(a)
    return np.triu(a) + np.triu(a, 1).T


def convert(rob, qp, R, nu, nudot, tau):
    """Pinocchio's derivatives at (qp, S nu, S ã) in our convention."""
    m, data = rob.model, rob.data
    d = 6 + rob.n
    S = rob.S(R)  # blockdiag(Rᵀ, Rᵀ, I)
    v_pin = S @ nu
    at = nudot.copy()
    at[0:3] += np.cross(nu[0:3], nu[3:6])  # ã = ν̇ + [v_b × ω_b; 0; 0]
    a_pin = S @ at

    def theta(y):  # ∂(Ŝ y)/∂x
        t = np.zeros((d, d))
        t[0:3, 3:6] = R.T @ skew(y[0:3])
        t[3:6, 3:6] = R.T @ skew(y[3:6])
        return t

    def xi(w):  # ∂(Ŝᵀ w)/∂x
        t = np.zeros((d, d))
        t[0:3, 3:6] = -skew(R @ w[0:3])
        t[3:6, 3:6] = -skew(R @ w[3:6])
        return t

    N = np.zeros((d, d))  # ∂ã/∂ν
    N[0:3, 0:3] = -skew(nu[3:6])
    N[0:3, 3:6] = skew(nu[0:3])

    dq, dv, da = pin.computeRNEADerivatives(m, data, qp, v_pin, a_pin)
    dq, dv, M = np.array(dq), np.array(dv), sym_upper(da)
    tau_pin = np.array(pin.rnea(m, data, qp, v_pin, a_pin))
    out = dict(
        drne_dx=S.T @ (dq @ S + dv @ theta(nu) + M @ theta(at)) + xi(tau_pin),
        drne_dnu=S.T @ (dv @ S + M @ S @ N),
        H=S.T @ M @ S,
        rne=S.T @ tau_pin,
    )
    # The last link's frame twist [ṗ; ω] = B v_l (v_l Pinocchio's LOCAL
    # frame velocity, B = blockdiag(R_f, R_f), R_f the frame's rotation):
    # at fixed ν, ∂/∂x = B (dvl_dq Ŝ + dvl_dv Θ(ν)) + [δθ_k × ṗ; δθ_k × ω]
    # per column k, δθ_k the frame Jacobian's angular column (the frame's
    # rotation along column k; v_pin = Ŝ ν moves with the attitude).
    # (Pinocchio's LOCAL_WORLD_ALIGNED linear partials are not ∂ṗ/∂q: they
    # lack ω × ∂p/∂q, so the LOCAL ones are converted.)
    # The last link carried by a joint (a frame on the base at its origin
    # has a zero derivative, nothing to compare); else the last link.
    carried = [f for f in rob.link_names if m.frames[rob.frame_ids[f]].parentJoint > 1]
    frame = (carried or rob.link_names)[-1]
    fid = rob.frame_ids[frame]
    pin.computeForwardKinematicsDerivatives(m, data, qp, v_pin, a_pin)
    pin.updateFramePlacements(m, data)
    dvl_dq, dvl_dv = pin.getFrameVelocityDerivatives(m, data, fid, pin.ReferenceFrame.LOCAL)
    rf = data.oMf[fid].rotation
    B = np.zeros((6, 6))
    B[0:3, 0:3], B[3:6, 3:6] = rf, rf
    vw = B @ np.array(pin.getFrameVelocity(m, data, fid, pin.ReferenceFrame.LOCAL).vector)
    jac = B @ np.array(dvl_dv) @ S
    dtw = B @ (np.array(dvl_dq) @ S + np.array(dvl_dv) @ theta(nu))
    for k in range(d):
        dtw[0:3, k] += np.cross(jac[3:6, k], vw[0:3])
        dtw[3:6, k] += np.cross(jac[3:6, k], vw[3:6])
    out.update(frame=frame, dframe_twist_dx=dtw, frame_jacobian=jac)
    tau_full = np.concatenate([np.zeros(6), tau])
    tp = S @ tau_full
    ddq_dq, ddq_dv, minv = pin.computeABADerivatives(m, data, qp, v_pin, tp)
    ddq_dq, ddq_dv, minv = np.array(ddq_dq), np.array(ddq_dv), sym_upper(minv)
    a = np.array(pin.aba(m, data, qp, v_pin, tp))
    out.update(
        dfd_dx=S.T @ (ddq_dq @ S + ddq_dv @ theta(nu) + minv @ theta(tau_full)) + xi(a),
        dfd_dnu=S.T @ ddq_dv @ S - N,
        dfd_dtau=S.T @ minv @ S,
    )
    # Where H is singular Pinocchio's forward dynamics is not finite:
    # those entries are left out (null).
    return {k: v if isinstance(v, str) else v.tolist() if np.all(np.isfinite(v)) else None
            for k, v in out.items()}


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
    # Large velocities: the velocity-product terms dominate.
    nu = rng.uniform(-3, 3, size=6 + n)
    nudot = rng.uniform(-2, 2, size=6 + n)
    tau = rng.uniform(-5, 5, size=n)
    g = np.array([0.0, 0.0, -9.81]) if k % 2 == 0 else rng.uniform(-10, 10, size=3)
    rob.set_gravity(g)
    R = quat_to_rot(*quat)
    qp = rob.q_pin(r_b, quat, q)
    H = rob.H(qp, R)
    ev = np.linalg.eigvalsh(H)
    case = dict(
        base_position=r_b.tolist(),
        base_quaternion=quat.tolist(),
        **motion_fields(q, nu, nudot, tau, g),
        H_positive_definite=bool(ev[0] > 0),
        H_condition=float(ev[-1] / ev[0]) if ev[0] > 0 else None,
    )
    case.update(convert(rob, qp, R, nu, nudot, tau))
    return case


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    urdfs = [a for a in sys.argv[2:] if a != "--corpus"]
    if "--corpus" in sys.argv[2:]:
        urdfs += corpus_urdfs() or []
    index = []
    for k, path in enumerate(urdfs):
        entry = dict(urdf=path, loaded=False, reason=None, fixture=None)
        try:
            rob = CorpusRobot(path)
        except Exception as e:  # Pinocchio refuses it, or a multi-DoF joint
            entry["reason"] = " ".join(str(e).split())[:300]
            index.append(entry)
            continue
        rng = np.random.default_rng(SEED + k)
        cases = [make_case(rob, rng, c) for c in range(N_CASES)]
        fx = dict(urdf=path, joint_names=rob.joint_names, cases=cases,
                  pinocchio_version=pin.__version__)
        name = f"{k:03d}.json"
        with open(os.path.join(out, name), "w") as fh:
            json.dump(fx, fh, allow_nan=False)
        entry.update(loaded=True, fixture=name)
        index.append(entry)
    with open(os.path.join(out, "index.json"), "w") as fh:
        json.dump(dict(pinocchio_version=pin.__version__, robots=index), fh, indent=1)
    print(f"{sum(e['loaded'] for e in index)} of {len(index)} URDFs loaded by Pinocchio")


if __name__ == "__main__":
    main()
