#!/usr/bin/env python3
"""Live Pinocchio references for multi-DoF joints (tests/multi_dof_pinocchio.rs).

    python tests/oracle/multi_dof.py REQUEST.json OUT.json

REQUEST lists models and states in spacearm's convention. A model is either
a URDF (`urdf`: loaded with `pin.buildModelFromUrdf(path,
pin.JointModelFreeFlyer())`, or without a root joint when `root_in_urdf`:
the URDF's own `world -> base` floating joint is the free-flyer) or a tree
description (`tree`: the same list of bodies the Rust side gives
spacearm's builder, made here into a `pin.Model` with
JointModelRevoluteUnaligned, JointModelPrismaticUnaligned, JointModelPlanar,
JointModelFreeFlyer and JointModelSpherical). Each model names its joints
with spacearm's kind and coordinate slots (`joints`: name, kind, idx_q,
idx_v), so that the one conversion below maps spacearm's state to
Pinocchio's and Pinocchio's results back:

- the root: spacearm's ν_b = [v_b; ω_b] is world-frame, Pinocchio's
  free-flyer velocity is local, [A_bᵀ v_b; A_bᵀ ω_b]; its quaternion is
  [x, y, z, w] where spacearm writes [w, x, y, z];
- an inner joint's velocity is the same in both (the child's twist
  relative to its parent in the child frame, linear then angular); its
  configuration: floating (p, [w, x, y, z]) is Pinocchio's (p, [x, y, z,
  w]), spherical [w, x, y, z] is [x, y, z, w], planar (x, y, θ) is
  (x, y, cos θ, sin θ), a continuous joint's θ is (cos θ, sin θ).

For every case OUT gets H, c (nle), rne, fd, momentum [H_b H_bm] ν and per
frame its world pose and Jacobian [J_b J_m] (ṗ of the frame origin and ω,
world), all in spacearm's order and convention.
"""

import json
import sys

import numpy as np
import pinocchio as pin


def quat_to_rot(w, x, y, z):
    return np.array(pin.Quaternion(w, x, y, z).normalized().toRotationMatrix())


def pose(p, R):
    return pin.SE3(np.array(R, dtype=float), np.array(p, dtype=float))


def build_tree(bodies):
    """A pin.Model from a tree description: per body its parent (body
    index, 0 the base), joint kind, joint placement in the parent link frame
    (p, R), axis, inertia (m, com, I about com) in its link frame and name.
    The root free-flyer is joint 1 (`root_joint`), body 0's inertia on it."""
    m = pin.Model()
    # Depth-first, as Pinocchio's algorithms need (a subtree's velocity
    # indices contiguous: its CRBA reads them so).
    order, stack = [], [0]
    while stack:
        k = stack.pop()
        order.append(k)
        stack.extend(reversed([c for c in range(1, len(bodies)) if bodies[c]["parent"] == k]))
    jid = {0: m.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")}
    for k in order:
        b = bodies[k]
        if k != 0:
            axis = np.array(b["axis"], dtype=float)
            axis /= np.linalg.norm(axis)
            kind = b["kind"]
            jm = {
                "revolute": lambda: pin.JointModelRevoluteUnaligned(axis),
                "prismatic": lambda: pin.JointModelPrismaticUnaligned(axis),
                "planar": pin.JointModelPlanar,
                "floating": pin.JointModelFreeFlyer,
                "spherical": pin.JointModelSpherical,
            }[kind]()
            jid[k] = m.addJoint(jid[b["parent"]], jm, pose(b["origin_p"], b["origin_R"]), b["joint"])
        j = jid[k]
        inertia = pin.Inertia(b["mass"], np.array(b["com"]), np.array(b["inertia"]))
        m.appendBodyToJoint(j, inertia, pin.SE3.Identity())
        m.addBodyFrame(b["name"], j, pin.SE3.Identity(), 0)
    return m


class MultiRobot:
    """A Pinocchio free-flyer model, its joints matched to spacearm's by name."""

    def __init__(self, spec):
        if "tree" in spec:
            self.model = build_tree(spec["tree"])
        elif spec.get("root_in_urdf"):
            self.model = pin.buildModelFromUrdf(spec["urdf"])
        else:
            self.model = pin.buildModelFromUrdf(spec["urdf"], pin.JointModelFreeFlyer())
        m = self.model
        self.data = m.createData()
        assert m.joints[1].nv == 6 and m.joints[1].nq == 7, m.joints[1]
        self.nv = m.nv - 6
        self.joints = spec["joints"]
        # Pinocchio velocity index of each of our velocity coordinates.
        self.vperm = np.zeros(6 + self.nv, dtype=int)
        self.vperm[0:6] = np.arange(6)
        for j in self.joints:
            pj = m.joints[m.getJointId(j["name"])]
            nv = pj.nv
            for k in range(nv):
                self.vperm[6 + j["idx_v"] + k] = pj.idx_v + k
        assert len(set(self.vperm)) == m.nv
        self.frames = spec["frames"]

    def q_pin(self, r_b, quat_wxyz, q):
        m = self.model
        qp = np.array(pin.neutral(m))
        # The root free-flyer's q is the base pose in its joint frame (the
        # identity, or a URDF floating joint's origin).
        base = m.jointPlacements[1].inverse() * pin.SE3(quat_to_rot(*quat_wxyz), np.array(r_b, dtype=float))
        qp[0:3] = base.translation
        qp[3:7] = pin.Quaternion(base.rotation).coeffs()
        for j in self.joints:
            pj = m.joints[m.getJointId(j["name"])]
            a, iq, kind = j["idx_q"], pj.idx_q, j["kind"]
            if kind == "floating":
                qp[iq:iq + 3] = q[a:a + 3]
                qp[iq + 3:iq + 7] = [q[a + 4], q[a + 5], q[a + 6], q[a + 3]]
            elif kind == "spherical":
                qp[iq:iq + 4] = [q[a + 1], q[a + 2], q[a + 3], q[a]]
            elif kind == "planar":
                qp[iq:iq + 4] = [q[a], q[a + 1], np.cos(q[a + 2]), np.sin(q[a + 2])]
            elif pj.nq == 2:  # continuous
                qp[iq:iq + 2] = [np.cos(q[a]), np.sin(q[a])]
            else:
                qp[iq] = q[a]
        return qp

    def S(self, R):
        """ν_pin = S ν_ours in Pinocchio's order."""
        n = 6 + self.nv
        S = np.zeros((n, n))
        for k in range(n):
            S[self.vperm[k], k] = 1.0
        S[0:3, 0:3] = R.T
        S[3:6, 3:6] = R.T
        return S

    def sdot_nu(self, R, nu):
        """Pinocchio's root acceleration at ν̇ = 0: [−ω_l × v_l; 0; 0]."""
        out = np.zeros(6 + self.nv)
        out[0:3] = -np.cross(R.T @ nu[3:6], R.T @ nu[0:3])
        return out


def case_out(rob, c):
    m, d = rob.model, rob.data
    m.gravity.linear = np.array(c["gravity"], dtype=float)
    R = quat_to_rot(*c["base_quaternion"])
    qp = rob.q_pin(c["base_position"], c["base_quaternion"], c["q"])
    nu, nudot, tau = np.array(c["nu"]), np.array(c["nu_dot"]), np.array(c["tau"])
    S = rob.S(R)
    v_pin, a_pin = S @ nu, S @ nudot + rob.sdot_nu(R, nu)
    M = np.array(pin.crba(m, d, qp))
    M = np.triu(M) + np.triu(M, 1).T
    H = S.T @ M @ S
    c_nle = S.T @ np.array(pin.rnea(m, d, qp, v_pin, rob.sdot_nu(R, nu)))
    rne = S.T @ np.array(pin.rnea(m, d, qp, v_pin, a_pin))
    tau_pin = S @ np.concatenate([np.zeros(6), tau])
    a = np.array(pin.aba(m, d, qp, v_pin, tau_pin))
    fd = S.T @ a  # the joints' entries (S is a permutation there)
    # The root's local acceleration to world time derivatives.
    wl, vl = v_pin[3:6], v_pin[0:3]
    fd[0:3] = R @ (a[0:3] + np.cross(wl, vl))
    fd[3:6] = R @ a[3:6]
    pin.forwardKinematics(m, d, qp, v_pin, a_pin)
    pin.computeJointJacobians(m, d, qp)
    pin.updateFramePlacements(m, d)
    LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    frames = {}
    for name in rob.frames:
        fid = m.getFrameId(name)
        J = np.array(pin.getFrameJacobian(m, d, fid, LWA)) @ S
        frames[name] = dict(
            position=np.array(d.oMf[fid].translation).tolist(),
            rotation=np.array(d.oMf[fid].rotation).tolist(),
            J=J.tolist(),
        )
    return dict(
        H=H.tolist(),
        c=c_nle.tolist(),
        rne=rne.tolist(),
        fd=fd.tolist(),
        momentum=(H[0:6, :] @ nu).tolist(),
        frames=frames,
    )


def main():
    req = json.load(open(sys.argv[1]))
    out = dict(pinocchio_version=pin.__version__, models=[])
    for spec in req["models"]:
        rob = MultiRobot(spec)
        out["models"].append(dict(name=spec["name"], cases=[case_out(rob, c) for c in spec["cases"]]))
    json.dump(out, open(sys.argv[2], "w"))


if __name__ == "__main__":
    main()
