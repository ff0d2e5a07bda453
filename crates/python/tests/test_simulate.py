"""Simulation from Python with the library's laws: the free-floating base
(torque laws, the seed's eqs. 10-12 and the task law of eq. 17) and the
flexible base (spacearm.FlexibleBase).

References: a live `spacearm simulate` of this checkout with the same
settings (the same Rust laws and driver, through the CLI), and physics the
code does not compute: a reactionless motion leaves the base at rest, the
task law realizes the commanded hand rate, the energy of a passive,
undamped flexible base is conserved and a damped one's never grows, and the
base frequency of trep is sqrt(k_y / M) / 2 pi."""

import math
import pickle
import subprocess

import numpy as np
import pytest

import spacearm
from conftest import ROBOTS, spacearm_bin

TREP_TOML = ROBOTS / "trep.flex.toml"


@pytest.fixture(scope="module")
def trep():
    return spacearm.FlexibleBase.from_files(ROBOTS / "trep.urdf", TREP_TOML)


@pytest.fixture(scope="module")
def ets7():
    return spacearm.Model.from_urdf(ROBOTS / "ets7.urdf")


def cli_simulate(tmp_path, robot, args):
    """`spacearm simulate` of this checkout: trajectory.csv as a structured array."""
    out = tmp_path / "cli"
    subprocess.run([spacearm_bin(), "simulate", str(ROBOTS / f"{robot}.urdf"), "--out", str(out),
                    "--quiet", "--no-animation", *args], capture_output=True, text=True,
                   check=True)
    return np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True)


def state_file(tmp_path, q):
    import json
    p = tmp_path / "state.json"
    p.write_text(json.dumps({"q": list(map(float, q))}))
    return str(p)


def csv_block(csv, prefix, names):
    return np.column_stack([csv[f"{prefix}{j}"] for j in names])


def compare_with_cli(csv, t, s, joints):
    np.testing.assert_allclose(t, csv["t"], rtol=0, atol=1e-12)
    for key, prefix in (("q", "q_"), ("qd", "qd_")):
        np.testing.assert_allclose(s[key], csv_block(csv, prefix, joints), rtol=1e-9,
                                   atol=1e-12, err_msg=key)
    r_b = np.column_stack([csv["r_b_x"], csv["r_b_y"], csv["r_b_z"]])
    np.testing.assert_allclose(s["base_position"], r_b, rtol=1e-9, atol=1e-13)


FLEX_CASES = {
    # Python law and keywords, and the same through the CLI.
    "passive": ({}, ["--controller", "torque"]),
    "suppression": ({"gain": 300.0}, ["--controller", "suppression", "--gain", "300"]),
    "reactionless": ({"xi": [0.3, -0.2, 0.4]},
                     ["--controller", "reactionless", "--xi", "0.3,-0.2,0.4"]),
    "superposed": ({"gain": 300.0, "xi": [0.3, -0.2, 0.4]},
                   ["--controller", "superposed", "--gain", "300", "--xi", "0.3,-0.2,0.4"]),
}


@pytest.mark.parametrize("law", sorted(FLEX_CASES))
def test_flexible_base_laws_are_the_cli_laws(trep, law, tmp_path):
    kw, cli = FLEX_CASES[law]
    q0 = np.radians([-40.0, 90.0, 70.0])
    d0 = [0.0, 0.01, 0.0, 0.0, 0.0, 0.0]
    csv = cli_simulate(tmp_path, "trep", [
        "--flex", str(TREP_TOML), "--state", state_file(tmp_path, q0), "--duration", "0.3",
        "--dt", "1e-3", "--deflection", "0,0.01,0,0,0,0", *cli])
    t, s, summary = trep.simulate(spacearm.State(q0), 0.3, 1e-3, law, deflection=d0, **kw)
    compare_with_cli(csv, t, s, trep.model.joint_names)
    assert summary["law"] == law
    assert summary["directions"] == ["y"]
    assert summary["initial_deflection"] == pytest.approx(d0, abs=1e-15)
    assert s["deflection"].shape == (len(t), 6)
    np.testing.assert_allclose(s["deflection"][:, 1], s["base_position"][:, 1], atol=1e-15)
    if law != "passive":
        assert summary["rns_dimension"] == 2


@pytest.mark.parametrize("law,kw,cli", [
    ("reactionless", {"xi": [0.1, -0.2, 0.3, 0.1, 0.2, -0.1]},
     ["--xi", "0.1,-0.2,0.3,0.1,0.2,-0.1"]),
    ("superposed", {"xi": [0.1, -0.2, 0.3, 0.1, 0.2, -0.1], "gain": 2.0},
     ["--xi", "0.1,-0.2,0.3,0.1,0.2,-0.1", "--gain", "2"]),
])
def test_free_floating_rate_laws_are_the_cli_laws(ets7, law, kw, cli, tmp_path):
    q0 = np.array([0.1, 0.4, -0.3, 0.7, 0.2, -0.5])
    csv = cli_simulate(tmp_path, "ets7", [
        "--state", state_file(tmp_path, q0), "--controller", law, "--duration", "0.5",
        "--dt", "0.01", *cli])
    t, s, summary = ets7.simulate(spacearm.State(q0), 0.5, 0.01, law, **kw)
    compare_with_cli(csv, t, s, ets7.joint_names)
    assert summary["rns_dimension"] == 3


def test_free_floating_reactionless_keeps_the_attitude(ets7):
    q0 = np.array([0.1, 0.4, -0.3, 0.7, 0.2, -0.5])
    _, s, summary = ets7.simulate(spacearm.State(q0), 1.0, 0.01, "reactionless",
                                  xi=np.full(6, 0.3))
    assert np.ptp(s["q"], axis=0).max() > 0.1  # the arm moves
    assert summary["max_attitude_deviation_rad"] < 1e-9
    assert summary["momentum_drift"] < 1e-12
    # Full coupling: the base stays still in position too.
    _, s, _ = ets7.simulate(spacearm.State(q0), 1.0, 0.01, "reactionless", kind="full",
                            xi=np.full(6, 0.3))
    assert np.abs(s["base_position"]).max() < 1e-9


def test_free_floating_task_law_realizes_the_hand_rate(ets7):
    """Eq. 17 as a law: the hand turns about its own y axis at 0.05 rad/s
    while the base attitude stays fixed."""
    q0 = np.radians([0.0, 30.0, -60.0, 30.0, 20.0, 10.0])
    rate = np.array([0.0, 0.05, 0.0])
    _, s, summary = ets7.simulate(spacearm.State(q0), 1.0, 0.02, "task", frame="hand",
                                  task_rate=rate, task_axes="frame")
    assert summary["max_attitude_deviation_rad"] < 1e-9
    for k in (0, len(s["q"]) // 2, -1):
        st = spacearm.State(s["q"][k], s["qd"][k], base_position=s["base_position"][k],
                            base_quaternion=s["base_quaternion"][k],
                            base_velocity=s["base_velocity"][k],
                            base_angular_velocity=s["base_angular_velocity"][k])
        j_b, j_m = ets7.frame_jacobian(st, "hand")
        nu_b = np.concatenate([s["base_velocity"][k], s["base_angular_velocity"][k]])
        omega = (j_b @ nu_b + j_m @ s["qd"][k])[3:]
        _, rot = ets7.frame_pose(st, "hand")
        np.testing.assert_allclose(omega, rot @ rate, atol=1e-10)


def test_dopri_and_rk4_agree(ets7):
    q0 = np.array([0.1, 0.4, -0.3, 0.7, 0.2, -0.5])
    kw = {"xi": np.full(6, 0.3)}
    t1, a, _ = ets7.simulate(spacearm.State(q0), 1.0, 0.01, "reactionless", **kw)
    t2, b, _ = ets7.simulate(spacearm.State(q0), 1.0, 0.1, "reactionless", integrator="dopri",
                             rtol=1e-11, atol=1e-13, **kw)
    assert t2[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(b["q"][-1], a["q"][-1], atol=1e-8)


def test_flexible_reactionless_leaves_the_base_at_rest(trep):
    q0 = np.radians([-40.0, 90.0, 70.0])
    xi = [0.3, -0.2, 0.4]
    _, s, summary = trep.simulate(spacearm.State(q0), 1.0, 1e-3, "reactionless", xi=xi,
                                  start_on_command=True)
    assert np.ptp(s["q"], axis=0).max() > 0.1
    assert summary["peak_deflection"] < 1e-9
    # The same joints moved without the RNS shake the base.
    _, _, pd = trep.simulate(spacearm.State(q0), 1.0, 1e-3, "pd", q_target=s["q"][-1],
                             kp=20.0, kd=1.0)
    assert pd["peak_deflection"] > 1e-4


def test_flexible_base_energy(trep):
    """Passive joints: with D_b = 0 the energy ½ nu'H nu + ½ dx'K dx is
    conserved (to RK4's error); with damping it never grows."""
    q0 = np.radians([-40.0, 90.0, 70.0])
    d0 = [0.0, 0.01, 0.0, 0.0, 0.0, 0.0]
    undamped = spacearm.FlexibleBase(trep.model, 'stiffness = [0, 5487, 0, 0, 0, 0]\n'
                                     'damping = [0, 0, 0, 0, 0, 0]\nmask = ["y"]\n')
    _, s, summary = undamped.simulate(spacearm.State(q0), 2.0, 1e-3, deflection=d0)
    e = s["total_energy"]
    assert e[0] == pytest.approx(0.5 * 5487 * 0.01 ** 2, rel=1e-12)
    assert np.abs(e - e[0]).max() < 1e-9 * e[0]
    _, s, damped = trep.simulate(spacearm.State(q0), 2.0, 1e-3, deflection=d0)
    e = s["total_energy"]
    assert np.diff(e).max() < 1e-12 * e[0]
    assert damped["total_energy_final"] < 0.6 * damped["total_energy_initial"]
    # Suppression (eq. 11) takes the energy out faster.
    _, _, sup = trep.simulate(spacearm.State(q0), 2.0, 1e-3, "suppression", gain=300.0,
                              deflection=d0)
    assert sup["total_energy_final"] < 0.1 * damped["total_energy_final"]


def test_base_modes_of_trep(trep):
    """trep deflects in y only (a translation): f = sqrt(k_y / M) / 2 pi at
    every posture."""
    for q in ([0.0, 0.0, 0.0], np.radians([-40.0, 90.0, 70.0])):
        modes = trep.modes(spacearm.State(q))
        assert modes["directions"] == ["y"]
        f = math.sqrt(5487.0 / trep.model.total_mass) / (2 * math.pi)
        assert modes["modes"][0]["frequency_hz"] == pytest.approx(f, rel=1e-12)


def test_flexible_base_attributes_and_pickle(trep):
    assert trep.directions == ["y"]
    assert trep.stiffness[1, 1] == 5487.0 and trep.stiffness[0, 0] == 0.0
    assert trep.damping.shape == (6, 6)
    assert "TREP" in trep.description
    again = pickle.loads(pickle.dumps(trep))
    q0 = np.radians([-40.0, 90.0, 70.0])
    a = trep.simulate(spacearm.State(q0), 0.05, 1e-3, deflection=[0, 0.01, 0, 0, 0, 0])
    b = again.simulate(spacearm.State(q0), 0.05, 1e-3, deflection=[0, 0.01, 0, 0, 0, 0])
    np.testing.assert_array_equal(a[1]["q"], b[1]["q"])


def test_simulation_bad_input(trep, ets7):
    st = spacearm.State(np.zeros(6))
    bad = [
        (lambda: ets7.simulate(st, 1.0, 1e-2, "magic"), "unknown law"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "suppression"), "needs `gain`"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "reactionless", xi=[1.0, 2.0]), "`xi`"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "reactionless", xi=[np.nan] * 6), "not finite"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "superposed", gain=np.eye(2)), "`gain`"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "task", task_rate=[0, 1, 0]), "`frame`"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "task", frame="nope", task_rate=[0, 1, 0]),
         "no link or frame"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "task", frame="hand", task_rate=[0, 1, 0],
                               task_axes="body"), "task_axes"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, "reactionless", xi=[0.0] * 6,
                               gravity=[0, 0, -9.81]),
         "gravity"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, integrator="euler"), "unknown integrator"),
        (lambda: ets7.simulate(st, 1.0, 1e-2, integrator="dopri", rtol=-1.0), "tol"),
        (lambda: ets7.simulate(st, -1.0, 1e-2), "positive"),
        (lambda: trep.simulate(spacearm.State(np.zeros(3)), 1.0, 1e-3,
                               deflection=[0.01, 0, 0, 0, 0, 0]), "initial state"),
        (lambda: trep.simulate(spacearm.State(np.zeros(3)), 1.0, 1e-3, "suppression",
                               gain=1.0, xi=[1, 1, 1]), "superposed"),
        (lambda: trep.simulate(spacearm.State(np.zeros(3)), 1.0, 1e-3, "superposed",
                               gain=[1.0, 2.0]), "`gain`"),
        (lambda: trep.simulate(spacearm.State(np.zeros(3)), 1.0, 1e-3, deflection=[0.0] * 5),
         "`deflection`"),
        (lambda: trep.simulate(spacearm.State(np.zeros(3)), 1.0, 1e-3, "reactionless",
                               kv=-1.0), "kv"),
    ]
    for call, words in bad:
        with pytest.raises(ValueError, match=words):
            call()
    with pytest.raises(spacearm.ModelError, match="flexible base"):
        spacearm.FlexibleBase(ets7, "stiffness = [1, 2]")
    with pytest.raises(spacearm.ModelError, match="cannot read"):
        spacearm.FlexibleBase.from_toml(ets7, ROBOTS / "missing.flex.toml")
    with pytest.raises(TypeError):
        spacearm.FlexibleBase("ets7.urdf", "")


def test_out_arrays_are_written_and_returned(ets7):
    """``out=``: the result written into a preallocated array (same numbers
    as a fresh result), shape checked."""
    rng = np.random.default_rng(3)
    st = spacearm.State(rng.uniform(-1, 1, (5, 6)), rng.normal(size=(5, 6)),
                        base_quaternion=rng.normal(size=(5, 4)))
    out = np.full((5, 12, 12), np.nan)
    h = ets7.crba(st, out=out)
    assert h is out or np.shares_memory(h, out)
    np.testing.assert_array_equal(out, ets7.crba(st))
    v = np.empty((5, 12))
    np.testing.assert_array_equal(ets7.rnea(st, np.zeros(12), out=v), ets7.rnea(st, np.zeros(12)))
    np.testing.assert_array_equal(ets7.aba(st, np.ones(6), out=v), ets7.aba(st, np.ones(6)))
    j = np.empty((5, 6, 12))
    j_b, j_m = ets7.frame_jacobian(st, "hand", out=j)
    np.testing.assert_array_equal(j_m, ets7.frame_jacobian(st, "hand")[1])
    with pytest.raises(ValueError, match="`out` has shape"):
        ets7.crba(st, out=np.empty((4, 12, 12)))
    with pytest.raises(ValueError, match="C-contiguous"):
        ets7.crba(st, out=np.empty((5, 12, 24))[:, :, ::2])
    with pytest.raises(TypeError):
        ets7.crba(st, out=np.empty((5, 12, 12), dtype=np.float32))


def params_file(tmp_path, params):
    """A `--params` TOML file of `params` (numbers, names, lists)."""
    def toml(v):
        if isinstance(v, str):
            return f'"{v}"'
        if isinstance(v, (list, tuple, np.ndarray)):
            return "[" + ", ".join(toml(x) for x in v) + "]"
        return repr(float(v))
    p = tmp_path / "params.toml"
    p.write_text("".join(f"{k} = {toml(v)}\n" for k, v in params.items()))
    return str(p)


# Every law of the library's table with its parameters, on each base it
# runs on: Python's keywords, which the CLI takes as --params keys.
Q_ETS7 = [0.1, 0.4, -0.3, 0.7, 0.2, -0.5]
FREE_LAWS = {
    "passive": {},
    "constant": {"tau": [0.2, -0.1, 0.05, 0.0, 0.1, -0.02]},
    "pd": {"q_target": [0.0] * 6, "kp": 20.0, "kd": 2.0},
    "reactionless": {"xi": [0.1, -0.2, 0.3, 0.1, 0.2, -0.1]},
    "suppression": {"gain": [1.0, 2.0, 3.0]},
    "superposed": {"gain": 2.0, "xi": [0.1, -0.2, 0.3, 0.1, 0.2, -0.1]},
    "task": {"frame": "hand", "task_rate": [0.0, 0.02, 0.0], "space": "angular"},
    "reach": {"frame": "hand", "reach_target": [2.0, 0.5, 1.0], "reach_law": "gj"},
}
FLEX_LAWS = {
    "passive": {},
    "constant": {"tau": [0.3, -0.2, 0.1]},
    "pd": {"kp": 30.0, "kd": 3.0},
    "reactionless": {"xi": [0.3, -0.2, 0.4], "kv": 40.0},
    "suppression": {"gain": 300.0},
    "superposed": {"gain": 300.0, "xi": [0.3, -0.2, 0.4]},
}


def test_the_cases_cover_the_library_table():
    table = spacearm._native.laws()
    assert sorted(FREE_LAWS) == sorted(n for n, free, _ in table if free)
    assert sorted(FLEX_LAWS) == sorted(n for n, _, flex in table if flex)


def assert_same(csv, t, s, joints, tau):
    """Bit-identical (to the CSV's 17 significant digits) samples."""
    np.testing.assert_allclose(t, csv["t"], rtol=1e-15, atol=0)
    blocks = [("q", "q_"), ("qd", "qd_")] + ([("tau", "tau_")] if tau else [])
    for key, prefix in blocks:
        np.testing.assert_allclose(s[key], csv_block(csv, prefix, joints), rtol=1e-12,
                                   atol=1e-15, err_msg=key)
    r_b = np.column_stack([csv["r_b_x"], csv["r_b_y"], csv["r_b_z"]])
    np.testing.assert_allclose(s["base_position"], r_b, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("law", sorted(FREE_LAWS))
def test_every_free_floating_law_gives_the_cli_trajectory(ets7, law, tmp_path):
    kw = FREE_LAWS[law]
    params = dict(kw, controller=law, duration=0.5, dt=0.01)
    csv = cli_simulate(tmp_path, "ets7", ["--state", state_file(tmp_path, Q_ETS7),
                                          "--params", params_file(tmp_path, params)])
    t, s, summary = ets7.simulate(spacearm.State(np.array(Q_ETS7)), 0.5, 0.01, law, **kw)
    assert summary["law"] == law
    assert_same(csv, t, s, ets7.joint_names, law in ("passive", "constant", "pd"))
    # The settings echo is the library's, the same through both interfaces
    # (the CLI adds the controller's name as given).
    import json
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert {k: v for k, v in cli["settings"].items() if k != "controller"} == summary["settings"]
    if law == "reach":
        assert cli["reach"] == summary["reach"]


@pytest.mark.parametrize("law", sorted(FLEX_LAWS))
def test_every_flexible_base_law_gives_the_cli_trajectory(trep, law, tmp_path):
    kw = FLEX_LAWS[law]
    q0 = [-0.7, 1.5, 1.2]
    params = dict(kw, controller=law, duration=0.2, dt=1e-3,
                  deflection=[0.0, 0.01, 0.0, 0.0, 0.0, 0.0])
    csv = cli_simulate(tmp_path, "trep", ["--flex", str(TREP_TOML), "--state",
                                          state_file(tmp_path, q0),
                                          "--params", params_file(tmp_path, params)])
    t, s, summary = trep.simulate(spacearm.State(np.array(q0)), 0.2, 1e-3, law,
                                  deflection=[0.0, 0.01, 0.0, 0.0, 0.0, 0.0], **kw)
    assert summary["law"] == law
    assert_same(csv, t, s, trep.model.joint_names, law in ("passive", "constant", "pd"))
