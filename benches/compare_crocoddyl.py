#!/usr/bin/env python3
"""spacearm's planner against Crocoddyl's FDDP on one problem (issue #28).

The problem: ETS-VII (robots/ets7.urdf) on a free-floating base from the
stand-by posture (0, -30, 60, -30, 10, 0) deg at rest with zero momentum;
reach Path A's final hand pose (as examples/ets7_reactionless computes it;
read from the `least_disturbance_goal` of examples/ets7_plan's summary.json)
in T = 20 s with N = 200 knots, semi-implicit Euler; the cost

    sum_k dt * (1/2 w_b |log(R_b R_b0^T)|^2 + 1/2 w_u |tau_k|^2)
      + 1/2 w_p |p_hand(T) - p*|^2 + 1/2 w_r |log(R_hand(T) R*^T)|^2,

the base unactuated. On the Crocoddyl side: a Pinocchio free-flyer model
of the same URDF, ActuationModelFloatingBase, DifferentialActionModel-
FreeFwdDynamics, IntegratedActionModelEuler (its Euler step is the
semi-implicit one), ResidualModelFrameRotation of the base frame (running),
ResidualModelControl (running), ResidualModelFrameTranslation and
ResidualModelFrameRotation of the hand (terminal, separate terms), SolverFDDP.
On the spacearm side: the same problem as a `spacearm plan` problem file
(model = "torque", goals as weighted terminal terms, no constraints). Both
start from zero torques, one thread each (OMP_NUM_THREADS=1; the planner is
single-threaded).

Both final trajectories are scored by one evaluator (Crocoddyl's rollout and
calc of its problem on each solver's torques). Reported: both final costs,
and the time each solver needs to reach a cost within 1 % of the better
final cost (from the per-iteration costs and times each solver records:
Crocoddyl's through a callback, spacearm's `history[].time_s` of its
summary.json).

Run (not on a shared machine: it times):

    python3 -m venv target/croc
    target/croc/bin/pip install crocoddyl==3.2.1 pin==4.0.0 libpinocchio==4.0.0
    cargo build --release -p spacearm-cli
    cargo run --release --example ets7_plan -- --no-animation   # the goal
    OMP_NUM_THREADS=1 target/croc/bin/python benches/compare_crocoddyl.py [--repeat 5]

(pin 4.0.0 and libpinocchio 4.0.0: beside pin 4.1.0 Crocoddyl 3.2.1's frame
residuals crash.) `--json FILE` writes the numbers.

`--weights W_POS,W_ROT,W_BASE,W_EFFORT` sets the four weights (default
1e8,1e6,1e6,1e-2, the stiff formulation: from zero torques Crocoddyl's FDDP
ends in a local minimum about 375 times costlier than spacearm's, and
started from spacearm's solution it stays there, so both solvers share that
minimum; `1e4,1e2,1e6,1e-2` is a formulation on which both reach the same
minimum from zero torques). Each solver's iterations and the time to 1 %
are reported; a solver that never gets within 1 % of the better cost has
time_to_1pct_s = Infinity.
"""

import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402
import crocoddyl  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
URDF = ROOT / "robots" / "ets7.urdf"
STANDBY_DEG = [0.0, -30.0, 60.0, -30.0, 10.0, 0.0]
JOINTS = [f"joint{k}" for k in range(1, 7)]
T, N = 20.0, 200
DT = T / N
W_BASE = 1e6  # 1/(rad^2 s)
W_EFFORT = 1e-2  # 1/((N m)^2 s)
W_POS = 1e8  # 1/m^2
W_ROT = 1e6  # 1/rad^2


def goal():
    path = ROOT / "target" / "ets7_plan" / "summary.json"
    if not path.exists():
        sys.exit(f"{path} is missing: run `cargo run --release --example ets7_plan` first")
    g = json.loads(path.read_text())["least_disturbance_goal"]
    return np.array(g["hand_position"]), g["hand_rpy_deg"]


def crocoddyl_problem(p_goal, r_goal):
    model = pin.buildModelFromUrdf(str(URDF), pin.JointModelFreeFlyer())
    model.gravity = pin.Motion.Zero()  # in orbit: no gravity (Pinocchio's default is 9.81 m/s² down)
    state = crocoddyl.StateMultibody(model)
    act = crocoddyl.ActuationModelFloatingBase(state)
    nu = act.nu
    base = model.getFrameId("base")
    hand = model.getFrameId("hand")
    run = crocoddyl.CostModelSum(state, nu)
    run.addCost(
        "base_rotation",
        crocoddyl.CostModelResidual(
            state, crocoddyl.ResidualModelFrameRotation(state, base, np.eye(3), nu)
        ),
        W_BASE,
    )
    run.addCost(
        "effort", crocoddyl.CostModelResidual(state, crocoddyl.ResidualModelControl(state, nu)), W_EFFORT
    )
    term = crocoddyl.CostModelSum(state, nu)
    term.addCost(
        "hand_translation",
        crocoddyl.CostModelResidual(
            state, crocoddyl.ResidualModelFrameTranslation(state, hand, p_goal, nu)
        ),
        W_POS,
    )
    term.addCost(
        "hand_rotation",
        crocoddyl.CostModelResidual(
            state, crocoddyl.ResidualModelFrameRotation(state, hand, r_goal, nu)
        ),
        W_ROT,
    )
    drun = crocoddyl.DifferentialActionModelFreeFwdDynamics(state, act, run)
    dterm = crocoddyl.DifferentialActionModelFreeFwdDynamics(state, act, term)
    arun = crocoddyl.IntegratedActionModelEuler(drun, DT)
    aterm = crocoddyl.IntegratedActionModelEuler(dterm, 0.0)
    q0 = pin.neutral(model)
    for name, d in zip(JOINTS, STANDBY_DEG):
        q0[model.joints[model.getJointId(name)].idx_q] = math.radians(d)
    x0 = np.concatenate([q0, np.zeros(model.nv)])
    return model, crocoddyl.ShootingProblem(x0, [arun] * N, aterm), nu


class Recorder(crocoddyl.CallbackAbstract):
    """(time since start, cost) after each iteration."""

    def __init__(self, t0):
        crocoddyl.CallbackAbstract.__init__(self)
        self.t0 = t0
        self.log = []

    def __call__(self, solver):
        self.log.append((time.perf_counter() - self.t0[0], solver.cost))


def solve_crocoddyl(problem, nu):
    solver = crocoddyl.SolverFDDP(problem)
    t0 = [0.0]
    rec = Recorder(t0)
    solver.setCallbacks([rec])
    xs = [problem.x0] * (N + 1)
    us = [np.zeros(nu)] * N
    t0[0] = time.perf_counter()
    solver.solve(xs, us, 500, False)
    wall = time.perf_counter() - t0[0]
    return [np.array(u) for u in solver.us], rec.log, wall, solver.iter


def spacearm_problem_file(p_goal, rpy_goal_deg):
    return f"""robot = "{URDF}"
frame = "hand"
model = "torque"
integrator = "semi_implicit_euler"
horizon = {T}
knots = {N}

[start]
q_deg = {STANDBY_DEG}

[goal]
constraints = false
hand_position = [{float(p_goal[0])!r}, {float(p_goal[1])!r}, {float(p_goal[2])!r}]
hand_rpy_deg = [{float(rpy_goal_deg[0])!r}, {float(rpy_goal_deg[1])!r}, {float(rpy_goal_deg[2])!r}]
rest = false

[weights]
base_attitude = {W_BASE}
effort = {W_EFFORT}
hand_position = {W_POS}
hand_orientation = {W_ROT}
"""


def solve_spacearm(p_goal, rpy_goal_deg, exe):
    with tempfile.TemporaryDirectory() as d:
        d = pathlib.Path(d)
        (d / "problem.toml").write_text(spacearm_problem_file(p_goal, rpy_goal_deg))
        r = subprocess.run(
            [exe, "plan", str(d / "problem.toml"), "--out", str(d / "out"), "--no-animation"],
            capture_output=True,
            text=True,
        )
        if not (d / "out" / "summary.json").exists():
            sys.exit(f"spacearm plan failed: {r.stderr.strip()}")
        summary = json.loads((d / "out" / "summary.json").read_text())
        rows = (d / "out" / "plan.csv").read_text().splitlines()
    head = rows[0].split(",")
    cols = [head.index(f"tau{k}") for k in range(1, 7)]
    us = [np.array([float(r.split(",")[c]) for c in cols]) for r in rows[1:-1]]
    log = [(h["time_s"], h["cost"]) for h in summary["history"]]
    return us, log, summary["solve_time_s"], summary["iterations"]


def score(problem, us_by_joint, model):
    """The Crocoddyl cost of joint torques (spacearm's joint order = URDF order)."""
    # Pinocchio's joint order may differ from the URDF's: map by name.
    order = [model.joints[model.getJointId(n)].idx_v - 6 for n in JOINTS]
    us = []
    for u in us_by_joint:
        v = np.zeros(6)
        for k, i in enumerate(order):
            v[i] = u[k]
        us.append(v)
    xs = problem.rollout(us)
    return problem.calc(xs, us), xs


def time_to(log, target):
    for t, c in log:
        if c <= target:
            return t
    return math.inf


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=1, help="solves per solver (the fastest counts)")
    ap.add_argument("--spacearm", default=str(ROOT / "target" / "release" / "spacearm"))
    ap.add_argument("--json", help="write the numbers to this file")
    ap.add_argument("--weights", default=None,
                    help="W_POS,W_ROT,W_BASE,W_EFFORT (1/m^2, 1/rad^2, 1/(rad^2 s), 1/((N m)^2 s))")
    a = ap.parse_args()
    global W_POS, W_ROT, W_BASE, W_EFFORT
    if a.weights:
        W_POS, W_ROT, W_BASE, W_EFFORT = (float(x) for x in a.weights.split(","))
    p_goal, rpy_deg = goal()
    r_goal = pin.rpy.rpyToMatrix(*[math.radians(x) for x in rpy_deg])
    model, problem, nu = crocoddyl_problem(p_goal, r_goal)
    croc, sa = [], []
    for _ in range(a.repeat):
        croc.append(solve_crocoddyl(problem, nu))
        sa.append(solve_spacearm(p_goal, rpy_deg, a.spacearm))
    # Crocoddyl's us are in its actuation order (the joints in Pinocchio's order).
    order = [model.joints[model.getJointId(n)].idx_v - 6 for n in JOINTS]
    croc_us = [np.array([u[i] for i in order]) for u in croc[0][0]]
    j_croc, _ = score(problem, croc_us, model)
    j_sa, _ = score(problem, sa[0][0], model)
    best = min(j_croc, j_sa)
    t_croc = min(time_to(c[1], 1.01 * best) for c in croc)
    # spacearm's own per-iteration costs (the same formulation, its dynamics).
    t_sa = min(time_to(s[1], 1.01 * best) for s in sa)
    out = {
        "weights": {"hand_translation": W_POS, "hand_rotation": W_ROT, "base_rotation": W_BASE,
                    "effort": W_EFFORT},
        "crocoddyl": {"final_cost": j_croc, "iterations": croc[0][3], "solve_time_s": min(c[2] for c in croc),
                      "time_to_1pct_s": t_croc},
        "spacearm": {"final_cost": j_sa, "iterations": sa[0][3], "solve_time_s": min(s[2] for s in sa),
                     "time_to_1pct_s": t_sa},
        "cost_ratio": j_sa / j_croc,
        "time_ratio": t_sa / t_croc if t_croc > 0 else math.inf,
        "speed_line_met": j_sa <= 1.01 * j_croc and t_sa <= 0.5 * t_croc,
    }
    print(json.dumps(out, indent=2))
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
