#!/usr/bin/env python3
"""Live Pinocchio references for the planar and fixed roots (tests/root_pinocchio.rs).

    python tests/oracle/roots.py OUT.json URDF [URDF ...]

Each URDF is loaded twice: with `pin.buildModelFromUrdf(f, pin.JointModelPlanar())`
(the planar root) and with `pin.buildModelFromUrdf(f)` (the fixed root, the
root link at the world origin). For random states it writes the eval keys
(docs/CONVENTIONS.md, "Root joint") converted to spacearm's convention:

planar root, ours nu_r = [xd, yd, psid; qd] (world), Pinocchio's
q = (x, y, cos psi, sin psi, ...) and v = [R2^T (xd, yd); psid; qd] with R2 the
2-D rotation by psi (its velocity is the child-frame twist), so
v_pin = S nu_r, S = blockdiag(R2^T, 1, I_n); H = S^T M S, generalized forces
S^T rnea(q, S nu, a_pin), a_pin = S nudot_r + [-(w x v_l)_xy; 0; 0] with
w x v_l = (-psid v_ly, psid v_lx); fd from aba's a: (xdd, ydd) =
R2 (a_xy + w x v_l), psidd = a_2; J = J_pin(LOCAL_WORLD_ALIGNED) S.

fixed root: q, v, a are the joints' own; H = M, J = J_pin(LOCAL_WORLD_ALIGNED).

Joint vectors and the joint rows and columns are in Pinocchio's joint order,
named by `joint_names` (the test maps them by name).
"""

import json
import sys

import numpy as np
import pinocchio as pin

SEED = 4242
N_CASES = 2


def slots(model, first):
    names, sl = [], []
    for j in range(first, model.njoints):
        jm = model.joints[j]
        assert jm.nv == 1, f"joint {model.names[j]} has nv = {jm.nv}"
        names.append(model.names[j])
        sl.append((jm.idx_q, jm.nq, jm.idx_v))
    return names, sl


def joints_q(qp, sl, q):
    for k, (iq, nq, _) in enumerate(sl):
        if nq == 1:
            qp[iq] = q[k]
        else:  # continuous: [cos, sin]
            qp[iq], qp[iq + 1] = np.cos(q[k]), np.sin(q[k])


def mass_matrix(m, d, qp):
    M = np.array(pin.crba(m, d, qp))
    return np.triu(M) + np.triu(M, 1).T


def case(path, root, rng, k):
    planar = root == "planar"
    m = pin.buildModelFromUrdf(path, pin.JointModelPlanar()) if planar else pin.buildModelFromUrdf(path)
    d = m.createData()
    mb = 3 if planar else 0
    names, sl = slots(m, 2 if planar else 1)
    n = len(names)
    assert m.nv == mb + n
    q = np.empty(n)
    for i, (iq, nq, _) in enumerate(sl):
        lo, hi = m.lowerPositionLimit[iq], m.upperPositionLimit[iq]
        if nq == 2 or not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
            lo, hi = -np.pi, np.pi
        q[i] = rng.uniform(max(lo, -np.pi), min(hi, np.pi))
    nu = rng.uniform(-1, 1, size=mb + n)
    nudot = rng.uniform(-1, 1, size=mb + n)
    tau = rng.uniform(-5, 5, size=n)
    g = np.zeros(3) if k % 2 == 0 else np.array([0.0, 0.0, -9.81])
    m.gravity.linear = g
    qp = np.zeros(m.nq)
    S = np.eye(mb + n)
    sdot = np.zeros(mb + n)  # a_pin at nudot = 0
    state = {}
    if planar:
        xy = rng.uniform(-1, 1, size=2)
        psi = rng.uniform(-np.pi, np.pi)
        qp[0:4] = [xy[0], xy[1], np.cos(psi), np.sin(psi)]
        c, s = np.cos(psi), np.sin(psi)
        R2 = np.array([[c, -s], [s, c]])
        S[0:2, 0:2] = R2.T
        vl = R2.T @ nu[0:2]
        sdot[0:2] = -np.array([-nu[2] * vl[1], nu[2] * vl[0]])
        state.update(base_position=xy.tolist(), base_yaw=psi,
                     base_velocity=nu[0:2].tolist(), base_yaw_rate=nu[2],
                     base_acceleration=nudot[0:2].tolist(), base_yaw_acceleration=nudot[2])
    joints_q(qp, sl, q)
    state.update(q=q.tolist(), qd=nu[mb:].tolist(), qdd=nudot[mb:].tolist(),
                 tau=tau.tolist(), gravity=g.tolist())
    v_pin = S @ nu
    H = S.T @ mass_matrix(m, d, qp) @ S
    c = S.T @ np.array(pin.rnea(m, d, qp, v_pin, sdot))
    rne = S.T @ np.array(pin.rnea(m, d, qp, v_pin, S @ nudot + sdot))
    a = np.array(pin.aba(m, d, qp, v_pin, np.concatenate([np.zeros(mb), tau])))
    fd = a.copy()
    if planar:
        vl = v_pin[0:2]
        wxv = np.array([-v_pin[2] * vl[1], v_pin[2] * vl[0]])
        fd[0:2] = R2 @ (a[0:2] + wxv)
    # The system centre of mass, the base body counted: Pinocchio's
    # centerOfMass leaves out the universe's body, where the fixed root's
    # root link sits (its inertia is model.inertias[0]).
    pin.forwardKinematics(m, d, qp)
    mass = sum(I.mass for I in m.inertias)
    com = sum(I.mass * d.oMi[i].act(I.lever) for i, I in enumerate(m.inertias)) / mass
    ref = dict(com=np.array(com).tolist(), H=H.tolist(), c=c.tolist(),
               rne=rne.tolist(), fd=fd.tolist())
    if planar:
        ref["momentum"] = (H[0:3, :] @ nu).tolist()
    pin.forwardKinematics(m, d, qp)
    pin.computeJointJacobians(m, d, qp)
    pin.updateFramePlacements(m, d)
    bodies = [f.name for f in m.frames if f.type == pin.FrameType.BODY]
    frame = bodies[rng.integers(len(bodies))] if k % 2 else bodies[-1]
    fid = m.getFrameId(frame, pin.FrameType.BODY)
    J = np.array(pin.getFrameJacobian(m, d, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)) @ S
    state["frame"] = frame
    ref.update(frame_position=np.array(d.oMf[fid].translation).tolist(),
               frame_rotation=np.array(d.oMf[fid].rotation).tolist(), J_m=J[:, mb:].tolist())
    if planar:
        Jb, Jm = J[:, 0:3], J[:, 3:]
        ref["J_b"] = Jb.tolist()
        ref["GJ"] = (Jm - Jb @ np.linalg.solve(H[0:3, 0:3], H[0:3, 3:])).tolist()
    return dict(urdf=path, root=root, joint_names=names, nbase=mb, state=state, reference=ref)


def main():
    out, paths = sys.argv[1], sys.argv[2:]
    rng = np.random.default_rng(SEED)
    cases = [case(p, r, rng, k) for p in paths for r in ("planar", "fixed") for k in range(N_CASES)]
    with open(out, "w") as fh:
        json.dump(dict(pinocchio_version=pin.__version__, cases=cases), fh, allow_nan=False)


if __name__ == "__main__":
    main()
