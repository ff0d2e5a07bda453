"""examples/python/ray_sweep.py on a local two-worker Ray cluster: the
sweep file is byte-identical to a live `spacearm sweep` of this checkout,
and the ETS-VII Monte Carlo runs and reports a distribution."""

import json
import os
import subprocess
import sys

import pytest

from conftest import ROBOTS, ROOT, need, spacearm_bin

SCRIPT = ROOT / "examples" / "python" / "ray_sweep.py"


@pytest.fixture(scope="module")
def ray_env():
    try:
        import ray  # noqa: F401
    except ImportError as e:
        need('Ray (pip install "./crates/python[ray]")', str(e))
    return dict(os.environ, RAY_USAGE_STATS_ENABLED="0")


def test_ray_sweep_is_byte_identical_to_spacearm_sweep(ray_env, tmp_path):
    robot = str(ROBOTS / "ur5.urdf")
    out = tmp_path / "ray.csv"
    subprocess.run([sys.executable, str(SCRIPT), "sweep", robot, "--samples", "157", "--seed", "3",
                    "--out", str(out), "--workers", "2", "--chunks-per-worker", "3"],
                   check=True, env=ray_env, capture_output=True, timeout=600)
    cli = tmp_path / "cli"
    subprocess.run([spacearm_bin(), "sweep", robot, "--samples", "157", "--seed", "3", "--out",
                    str(cli), "--quiet"], check=True, capture_output=True)
    assert out.read_bytes() == (cli / "sweep.csv").read_bytes()


def test_ets7_monte_carlo_reports_a_distribution(ray_env, tmp_path):
    out = tmp_path / "mc.json"
    subprocess.run([sys.executable, str(SCRIPT), "ets7-mc", str(ROBOTS / "ets7.urdf"), "--trials",
                    "3", "--seed", "2", "--out", str(out), "--workers", "2"],
                   check=True, env=ray_env, capture_output=True, timeout=600)
    s = json.loads(out.read_text())
    d = s["max_attitude_deviation_deg"]
    nominal = s["nominal_path_b_max_attitude_deviation_deg"]
    assert s["trials"] == 3 and len(s["trials_detail"]) == 3
    assert d["min"] <= d["p50"] <= d["max"]
    # ±10 % mass properties move the disturbance, not its order of magnitude;
    # Path A (reactionless) stays far below Path B.
    assert 0.5 * nominal < d["mean"] < 1.5 * nominal, (d, nominal)
    assert s["nominal_path_a_max_attitude_deviation_deg"] < 0.1 * nominal
    assert all(t["draws"] >= 7 for t in s["trials_detail"])
