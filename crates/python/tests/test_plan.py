"""Planning from Python: `spacearm.plan(problem_file)` gives the result of
`spacearm plan` on the same file (iterations, cost, controls, terminal
errors), a plan that does not converge comes back with its best iterate
and `converged` false, and a bad problem file is a ValueError."""

import json
import subprocess

import numpy as np
import pytest

import spacearm
from conftest import ROOT, spacearm_bin

PROBLEM = ROOT / "examples" / "plan" / "ets7_least_disturbance.toml"


def small_problem(tmp_path, **replace):
    """The example problem file at 30 knots (quick), with text replaced."""
    text = PROBLEM.read_text().replace("knots = 100", "knots = 30")
    text = text.replace('robot = "../../robots/ets7.urdf"',
                        f'robot = "{(ROOT / "robots" / "ets7.urdf").as_posix()}"')
    for old, new in replace.items():
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / "problem.toml"
    path.write_text(text)
    return path


def test_plan_matches_the_command_line(tmp_path):
    path = small_problem(tmp_path)
    r = spacearm.plan(str(path))
    s = r["summary"]
    assert s["converged"]
    assert s["final_hand_position_error_m"] <= 1e-4
    assert s["replayed"]["max_state_difference"] <= 1e-6
    assert r["controls"].shape == (30, 6) and r["q"].shape == (31, 6)
    out = tmp_path / "out"
    subprocess.run([spacearm_bin(), "plan", str(path), "--out", str(out), "--no-animation"],
                   capture_output=True, text=True, check=True)
    cli = json.loads((out / "summary.json").read_text())
    assert cli["iterations"] == s["iterations"]
    assert abs(cli["cost"] - s["cost"]) <= 1e-12 * abs(s["cost"])
    rows = (out / "plan.csv").read_text().splitlines()
    head = rows[0].split(",")
    cols = [head.index(f"qdd{k}") for k in range(1, 7)]
    u = np.array([[float(row.split(",")[c]) for c in cols] for row in rows[1:-1]])
    assert np.allclose(u, np.degrees(r["controls"]), rtol=1e-12, atol=1e-12)
    q = np.array([[float(x) for x in row.split(",")[1:7]] for row in rows[1:]])
    assert np.allclose(q, np.degrees(r["q"]), rtol=0, atol=1e-9)


def test_unreachable_goal_returns_the_best_iterate(tmp_path):
    path = small_problem(tmp_path, **{
        "hand_position = [-0.5113537916398209,": "hand_position = [20.0,",
        "[warm_start]": "[solver]\nmax_iterations = 40\n\n[warm_start]"})
    r = spacearm.plan(str(path))
    s = r["summary"]
    assert not s["converged"]
    assert np.isfinite(s["final_hand_position_error_m"]) and s["final_hand_position_error_m"] > 10
    assert np.all(np.isfinite(r["q"]))


def test_bad_problem_files_are_value_errors(tmp_path):
    for replace, msg in [({"knots = 30": "knots = 0"}, "zero knot"),
                         ({"effort = 1.0": "effort = nan"}, "weights.effort"),
                         ({"horizon = 20.0": "horizon = 20.0\nknot = 3"}, "unknown field")]:
        path = small_problem(tmp_path, **replace)
        with pytest.raises(ValueError, match=msg):
            spacearm.plan(str(path))


def test_flexible_base_plan_matches_the_command_line(tmp_path):
    """A flexible-base problem file (model = "flexible", its flex file
    beside it): spacearm.plan gives the command line's result, and the
    replayed base is still at T."""
    text = (ROOT / "examples" / "plan" / "trep_flexible.toml").read_text()
    text = text.replace("knots = 60", "knots = 30")
    text = text.replace('"../../robots/', f'"{(ROOT / "robots").as_posix()}/')
    path = tmp_path / "flex.toml"
    path.write_text(text)
    r = spacearm.plan(str(path))
    s = r["summary"]
    assert s["converged"]
    assert s["replayed"]["final_base_deflection"] <= 1e-6
    assert r["controls"].shape == (30, 3)
    out = tmp_path / "out"
    subprocess.run([spacearm_bin(), "plan", str(path), "--out", str(out), "--no-animation"],
                   capture_output=True, text=True, check=True)
    cli = json.loads((out / "summary.json").read_text())
    assert cli["iterations"] == s["iterations"]
    assert abs(cli["cost"] - s["cost"]) <= 1e-12 * abs(s["cost"])
    with pytest.raises(ValueError, match="flex"):
        path.write_text(text.replace('flex = ', '# flex = '))
        spacearm.plan(str(path))
