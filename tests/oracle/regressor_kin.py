#!/usr/bin/env python3
"""Live Pinocchio references for tests/regressor_pinocchio.rs.

    python tests/oracle/regressor_kin.py OUT.json

For every shipped robot (robots/*.urdf, free-flyer at the root link) and a
few random states with large velocities: Pinocchio's
`computeJointTorqueRegressor` with its rows converted to ours (Sᵀ Y_pin,
docs/CONVENTIONS.md) and the world placement of each of its joint frames
(the columns' parameters are in those frames; the Rust side rotates them
into our body frames), `computeCentroidalDynamicsDerivatives`' dh_dq
converted to ∂[P; L_b]/∂x (below, in `case`), and
`getFrameVelocityDerivatives` (LOCAL) of the
last link frame converted to our tangent convention (docs/CONVENTIONS.md,
*Derivatives*):

    ∂V/∂x = R₂ (dv_dq Sx + dv_dv ∂(S ν)/∂x) − [[R_p v_l]×; [R_p ω_l]×] J_ω
    ∂V/∂ν = R₂ dv_dv S

with S = blockdiag(A_bᵀ, A_bᵀ, I) (both the velocity map and the tangent
map: Pinocchio's free-flyer tangent is local, on the right), R₂ =
blockdiag(R_p, R_p), ∂(S ν)/∂δθ_b = [A_bᵀ [v_b]×; A_bᵀ [ω_b]×; 0] and J_ω
our frame Jacobian's angular rows.
"""

import json
import os
import sys

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from generate import Robot, motion_fields, quat_to_rot, skew  # noqa: E402

ROBOTS = ["ets7", "ur5", "iiwa7", "dual_arm", "planar_2link", "trep", "ets7_wheels"]
CASES = 3


def case(rob, rng, k):
    m, d, n = rob.model, rob.data, rob.n
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    r_b = rng.uniform(-2, 2, size=3)
    q = rng.uniform(-3, 3, size=n)
    nu = rng.uniform(-3, 3, size=6 + n)
    nudot = rng.uniform(-3, 3, size=6 + n)
    g = np.zeros(3) if k % 2 == 0 else np.array([0.3, -1.0, -9.81])
    rob.set_gravity(g)
    R = quat_to_rot(*quat)
    qp = rob.q_pin(r_b, quat, q)
    S = rob.S(R)
    v_pin = S @ nu
    a_pin = S @ nudot + rob.sdot_nu(R, nu, n)
    Y = np.array(pin.computeJointTorqueRegressor(m, d, qp, v_pin, a_pin))
    rows = S.T @ Y
    pin.forwardKinematics(m, d, qp, v_pin)
    joints = [dict(name=m.names[j], rotation=np.array(d.oMi[j].rotation).tolist(),
                   translation=np.array(d.oMi[j].translation).tolist())
              for j in range(1, m.njoints)]
    # Frame velocity derivatives of the last link frame.
    frame = rob.link_names[-1]
    fid = rob.frame_ids[frame]
    pin.computeForwardKinematicsDerivatives(m, d, qp, v_pin, a_pin)
    pin.updateFramePlacements(m, d)
    dv_dq, dv_dv = pin.getFrameVelocityDerivatives(m, d, fid, pin.ReferenceFrame.LOCAL)
    dv_dq, dv_dv = np.array(dv_dq), np.array(dv_dv)
    vl = np.array(pin.getFrameVelocity(m, d, fid, pin.ReferenceFrame.LOCAL).vector)
    Rp = np.array(d.oMf[fid].rotation)
    R2 = np.zeros((6, 6))
    R2[0:3, 0:3] = Rp
    R2[3:6, 3:6] = Rp
    dS = np.zeros((6 + n, 6 + n))
    dS[0:3, 3:6] = R.T @ skew(nu[0:3])
    dS[3:6, 3:6] = R.T @ skew(nu[3:6])
    pin.computeJointJacobians(m, d, qp)
    J = np.array(pin.getFrameJacobian(m, d, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)) @ S
    Jw = J[3:6, :]
    dx = R2 @ (dv_dq @ S + dv_dv @ dS)
    dx[0:3, :] -= skew(Rp @ vl[0:3]) @ Jw
    dx[3:6, :] -= skew(Rp @ vl[3:6]) @ Jw
    # The momentum's derivative at fixed ν, [P; L about r_b] (world): from
    # the centroidal momentum h_g = A_g v (world axes, about the CoM c) and
    # its derivative dh_dq, converted as the twist above, then shifted to
    # r_b: L_b = L_g + (c − r_b) × P.
    dh_dq = np.array(pin.computeCentroidalDynamicsDerivatives(m, d, qp, v_pin, a_pin)[0])
    ag = np.array(pin.computeCentroidalMap(m, d, qp))
    hg = ag @ v_pin
    c = np.array(pin.centerOfMass(m, d, qp))
    jc = np.array(pin.jacobianCenterOfMass(m, d, qp)) @ S
    dhg = dh_dq @ S + ag @ dS
    dr = np.zeros((3, 6 + n))
    dr[:, 0:3] = np.eye(3)
    dmom = np.vstack([dhg[0:3], dhg[3:6] + skew(c - r_b) @ dhg[0:3] - skew(hg[0:3]) @ (jc - dr)])
    return dict(
        dmomentum_dx=dmom.tolist(),
        base_position=r_b.tolist(),
        base_quaternion=quat.tolist(),
        **motion_fields(q, nu, nudot, np.zeros(n), g),
        regressor=rows.tolist(),
        regressor_joints=joints,
        frame=frame,
        dtwist_dx=dx.tolist(),
        dtwist_dnu=(R2 @ dv_dv @ S).tolist(),
    )


def main():
    out = []
    for k, name in enumerate(ROBOTS):
        rel = f"robots/{name}.urdf"
        rob = Robot(os.path.join(ROOT, rel))
        rng = np.random.default_rng(2700 + k)
        out.append(dict(urdf=rel, joint_names=rob.joint_names,
                        cases=[case(rob, rng, c) for c in range(CASES)]))
    with open(sys.argv[1], "w") as fh:
        json.dump(dict(pinocchio_version=pin.__version__, robots=out), fh, allow_nan=False)


if __name__ == "__main__":
    main()
