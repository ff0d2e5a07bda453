"""Independent replay of planned joint paths (tests/plan_pinocchio.rs): a
free-floating robot whose joints follow q̇(t) = a_k + b_k (t - t_k) on each
knot interval [t_k, t_k + dt] from q_0, at zero momentum. Pinocchio's
centroidal momentum map A_g gives the base velocity (local frame) from
A_g[:, :6] v_b + A_g[:, 6:] q̇ = 0; the configuration is integrated by RK4
on the Lie group (pin.integrate), `substeps` steps per interval.

Input (argv[1], JSON): {"urdf", "joint_names" (the order of q), "dt",
"substeps", "frame", "q0", "cases": [{"name", "a": [[...]], "b": [[...]]}]}.
Output (argv[2], JSON): per case, the base rotation angle from the start at
each knot (rad), the base rotation vector log3(R_b(T)) (world = initial
frame, rad), the frame's final world position (m) and rotation matrix.
Pinocchio 4.1, numpy."""
import json
import sys

import numpy as np
import pinocchio as pin

spec = json.load(open(sys.argv[1]))
m = pin.buildModelFromUrdf(spec["urdf"], pin.JointModelFreeFlyer())
m.gravity = pin.Motion.Zero()
d = m.createData()
iq = [m.joints[m.getJointId(n)].idx_q for n in spec["joint_names"]]
iv = [m.joints[m.getJointId(n)].idx_v for n in spec["joint_names"]]
frame = m.getFrameId(spec["frame"])
dt, sub = spec["dt"], spec["substeps"]


def velocity(q, qd_ours):
    v = np.zeros(m.nv)
    for k, i in enumerate(iv):
        v[i] = qd_ours[k]
    ag = pin.computeCentroidalMap(m, d, q)
    v[:6] = -np.linalg.solve(ag[:, :6], ag[:, 6:] @ v[6:])
    return v


out = {}
for case in spec["cases"]:
    q = pin.neutral(m)
    for k, i in enumerate(iq):
        q[i] = spec["q0"][k]
    r0 = pin.Quaternion(q[3:7]).toRotationMatrix()
    angles = [0.0]
    h = dt / sub
    for a, b in zip(case["a"], case["b"]):
        a, b = np.array(a), np.array(b)
        for s in range(sub):
            t = s * h
            k1 = velocity(q, a + b * t)
            k2 = velocity(pin.integrate(m, q, 0.5 * h * k1), a + b * (t + 0.5 * h))
            k3 = velocity(pin.integrate(m, q, 0.5 * h * k2), a + b * (t + 0.5 * h))
            k4 = velocity(pin.integrate(m, q, h * k3), a + b * (t + h))
            q = pin.integrate(m, q, h / 6 * (k1 + 2 * k2 + 2 * k3 + k4))
        r = pin.Quaternion(q[3:7]).toRotationMatrix()
        angles.append(float(np.linalg.norm(pin.log3(r @ r0.T))))
    pin.framesForwardKinematics(m, d, q)
    f = d.oMf[frame]
    r = pin.Quaternion(q[3:7]).toRotationMatrix()
    out[case["name"]] = {
        "base_angle": angles,
        "base_rotation": pin.log3(r @ r0.T).tolist(),
        "frame_position": f.translation.tolist(),
        "frame_rotation": f.rotation.tolist(),
        "q_final": [float(q[i]) for i in iq],
    }
json.dump(out, open(sys.argv[2], "w"))
