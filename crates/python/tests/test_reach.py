"""Reaching from Python: `spacearm.ik` checked by the package's own forward
kinematics (`Model.frame_pose`) and against `spacearm ik`; `spacearm.reach`
(GJ tracks the line, the fixed-base Jacobian misses it, the reactionless
reach keeps the base attitude); `sweep_rows(..., metrics=True)` against
`spacearm sweep --metrics`."""

import json
import subprocess

import numpy as np
import pytest

import spacearm
from conftest import ROBOTS, spacearm_bin

STANDBY = np.radians([0.0, -30.0, 60.0, -30.0, 10.0, 0.0])


@pytest.fixture(scope="module")
def ets7():
    return spacearm.Model.from_urdf(str(ROBOTS / "ets7.urdf"))


def hand_position(model, q):
    s = spacearm.State(np.asarray(q, dtype=float), np.zeros(len(q)))
    return np.asarray(model.frame_pose(s, "hand")[0])


def test_ik_lands_on_the_target_by_forward_kinematics(ets7):
    target = [-0.5, -0.2, 2.0]
    r = spacearm.ik(ets7, "hand", target)
    assert r["converged"] and r["position_error"] < 1e-9
    assert np.linalg.norm(hand_position(ets7, r["q"]) - target) < 1e-8
    out = subprocess.run([spacearm_bin(), "ik", str(ROBOTS / "ets7.urdf"), "--frame", "hand",
                          "--target", "-0.5,-0.2,2.0", "--json"],
                         capture_output=True, text=True, check=True)
    assert np.allclose(json.loads(out.stdout)["q"], r["q"], atol=1e-12)


def test_ik_out_of_reach_and_bad_input(ets7):
    with pytest.raises(spacearm.SpacearmError, match="^target out of reach: it is 40"):
        spacearm.ik(ets7, "hand", [40.0, 0.0, 0.0], restarts=1)
    with pytest.raises(ValueError):
        spacearm.ik(ets7, "hand", [0.0, float("nan"), 0.0])
    with pytest.raises(ValueError):
        spacearm.ik(ets7, "no_such_frame", [0.0, 0.0, 0.0])


def test_ik_no_solution_found_for_a_pose_the_planar_arm_cannot_take():
    # trep's three joints turn about the base z axis: the hand cannot tilt,
    # so an FK position with a tilted attitude is within the reach bound but
    # unreachable (by 0.5 rad at least).
    trep = spacearm.Model.from_urdf(str(ROBOTS / "trep.urdf"))
    s = spacearm.State(np.array([0.3, 0.8, -0.5]), np.zeros(3))
    p, _ = trep.frame_pose(s, "hand")
    with pytest.raises(spacearm.SpacearmError,
                       match=r"^no solution found: best residual .* m and .* deg .*\(5 restart"):
        spacearm.ik(trep, "hand", [p[0], p[1], p[2], 0.5, 0.0, 0.0], restarts=5)


def test_reach_laws(ets7):
    p0 = hand_position(ets7, STANDBY)
    goal = p0 + [0.3, 0.0, 0.0]
    gj = spacearm.reach(ets7, "hand", goal, 20.0, q=STANDBY, gain=0.0)
    assert np.linalg.norm(gj["frame_position"][-1] - goal) < 1e-6
    assert gj["max_base_attitude_deviation"] > 1e-3
    fixed = spacearm.reach(ets7, "hand", goal, 20.0, law="fixed-base", q=STANDBY, gain=0.0)
    assert np.linalg.norm(fixed["frame_position"][-1] - goal) > 0.01
    back = p0 - [0.3, 0.0, 0.0]
    rl = spacearm.reach(ets7, "hand", back, 20.0, law="reactionless", q=STANDBY, gain=1.0)
    assert rl["report"]["remaining_distance_m"] < 1e-3
    assert rl["report"]["reached"] == (rl["report"]["remaining_distance_m"] <= 1e-4)
    assert rl["max_base_attitude_deviation"] < 1e-10
    with pytest.raises(ValueError, match="unknown reach law"):
        spacearm.reach(ets7, "hand", goal, 1.0, law="fast")
    # The same run as Model.simulate(law="reach") (one run specification).
    s0 = spacearm.State(STANDBY)
    t, states, summary = ets7.simulate(s0, 20.0, 0.05, law="reach", frame="hand",
                                       reach_target=back, reach_law="reactionless", gain=1.0,
                                       integrator="dopri", rtol=1e-10, atol=1e-12)
    assert np.array_equal(t, rl["t"])
    assert np.array_equal(states["q"], rl["q"])
    assert summary["reach"] == {k: v for k, v in rl["report"].items() if k != "time"}
    assert summary["settings"]["law"] == "reach"
    assert summary["settings"]["reach"]["reach_law"] == "reactionless"


def test_sweep_metrics_rows_are_the_cli_ones(ets7, tmp_path):
    subprocess.run([spacearm_bin(), "sweep", str(ROBOTS / "ets7.urdf"), "--samples", "12",
                    "--seed", "5", "--out", str(tmp_path), "--quiet", "--metrics"],
                   check=True, capture_output=True)
    text = (tmp_path / "sweep.csv").read_text()
    ours = spacearm.sweep_header(ets7, metrics=True) + "\n" + spacearm.sweep_rows(
        ets7, 5, 0, 12, metrics=True)
    assert ours == text
    plain = spacearm.sweep_rows(ets7, 5, 0, 12)
    for a, b in zip(plain.splitlines(), spacearm.sweep_rows(ets7, 5, 0, 12, metrics=True).splitlines()):
        assert b.startswith(a + ",")
