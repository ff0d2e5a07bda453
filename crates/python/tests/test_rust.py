"""The Python results against the Rust ones: `spacearm eval` (the binary of
this checkout) on the same STATE.json gives the same numbers as
Model.eval and as the per-quantity functions, and `spacearm sweep`'s CSV
rows are those of spacearm.sweep_rows."""

import json
import subprocess

import numpy as np
import pytest

import spacearm
from conftest import ROOT, ROBOTS, SHIPPED, spacearm_bin


def run_eval(robot, state, tmp_path):
    p = tmp_path / "state.json"
    p.write_text(json.dumps(state))
    out = subprocess.run([spacearm_bin(), "eval", str(ROBOTS / f"{robot}.urdf"), "--state", str(p)],
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def state_dict(model, rng, frame):
    n = model.dof
    return {
        "base_position": rng.normal(size=3).tolist(),
        "base_quaternion": rng.normal(size=4).tolist(),
        "q": rng.uniform(-1, 1, n).tolist(),
        "base_velocity": rng.normal(size=3).tolist(),
        "base_angular_velocity": rng.normal(size=3).tolist(),
        "qd": rng.normal(size=n).tolist(),
        "base_acceleration": rng.normal(size=3).tolist(),
        "base_angular_acceleration": rng.normal(size=3).tolist(),
        "qdd": rng.normal(size=n).tolist(),
        "tau": rng.normal(size=n).tolist(),
        "gravity": [0.0, 0.0, -9.81],
        "frame": frame,
    }


@pytest.mark.parametrize("robot", SHIPPED)
def test_eval_is_the_cli_eval(robots, robot, tmp_path):
    model = robots[robot]
    rng = np.random.default_rng(len(robot))
    s = state_dict(model, rng, model.frame_names[-1])
    ref = run_eval(robot, s, tmp_path)
    ours = model.eval(s)
    assert list(ours) == list(ref)
    for key, value in ref.items():
        if key in ("root", "nbase", "nq", "nv", "base_v_names", "joint_names", "q_names",
                   "v_names", "frame"):
            assert ours[key] == value
        else:
            np.testing.assert_array_equal(ours[key], np.asarray(value), err_msg=key)
    # The per-quantity functions give the same numbers (same Rust code).
    st = spacearm.State(s["q"], s["qd"], base_position=s["base_position"],
                        base_quaternion=s["base_quaternion"], base_velocity=s["base_velocity"],
                        base_angular_velocity=s["base_angular_velocity"])
    acc = s["base_acceleration"] + s["base_angular_acceleration"] + s["qdd"]
    g = s["gravity"]
    np.testing.assert_allclose(model.crba(st), ref["H"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(model.nonlinear_effects(st, g), ref["c"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.rnea(st, acc, g), ref["rne"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.aba(st, s["tau"], g), ref["fd"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.momentum(st), ref["momentum"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.center_of_mass(st), ref["com"], rtol=1e-12, atol=1e-12)
    p, r = spacearm.f_kin_e(model, st, s["frame"])
    np.testing.assert_allclose(p, ref["frame_position"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(r, ref["frame_rotation"], rtol=1e-12, atol=1e-12)
    jb, jm = model.frame_jacobian(st, s["frame"])
    np.testing.assert_allclose(jb, ref["J_b"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(spacearm.calc_je(model, st, s["frame"]), ref["J_m"], atol=1e-12)
    np.testing.assert_allclose(spacearm.calc_gj(model, st, s["frame"]), ref["GJ"], atol=1e-9)


def test_eval_names_the_root_and_counts_the_coordinates():
    """`root`, `nbase`, `base_v_names`, `nq` and `nv` of Model.eval: the
    root asked for, m_b = 6, 3, 0 with that many base names and the size
    of H, and n_q ≠ n_v on a tree with an inner planar and floating joint
    (counted here from the URDF's joint types: 1 + 3 + 1 + 1 + 7 and
    1 + 3 + 1 + 1 + 6)."""
    for root, nbase in [("free", 6), ("planar", 3), ("fixed", 0)]:
        m = spacearm.Model.from_urdf(str(ROBOTS / "ets7.urdf"), root=root)
        out = m.eval({"q": [0.1] * 6})
        assert out["root"] == root
        assert out["nbase"] == nbase and len(out["base_v_names"]) == nbase
        assert (out["nq"], out["nv"]) == (6, 6)
        assert out["H"].shape == (nbase + 6, nbase + 6)
    m = spacearm.Model.from_urdf(str(ROOT / "tests" / "multi_dof_urdf" / "planar_floating_arm.urdf"))
    q = [0.1, 0.2, -0.1, 0.3, 0.4, 0.05, 0.5, -0.2, 0.1, 1.0, 0.0, 0.0, 0.0]
    out = m.eval({"q": q})
    assert (out["root"], out["nq"], out["nv"]) == ("free", 13, 12)
    assert len(out["q_names"]) == 13 and len(out["v_names"]) == 12
    assert out["H"].shape == (18, 18)


def test_eval_errors_are_the_cli_messages(robots, tmp_path):
    model = robots["planar_2link"]
    with pytest.raises(ValueError, match="`q` has 3 entries, expected 2"):
        model.eval({"q": [0, 0, 0]})
    with pytest.raises(ValueError, match="did you mean `base_position`"):
        model.eval({"base_postion": [0, 0, 0]})
    with pytest.raises(ValueError, match="malformed JSON in the value of `qd`"):
        model.eval({"qd": [0.0, float("nan")]})
    with pytest.raises(ValueError, match="no link or frame `nose`"):
        model.eval({"frame": "nose"})


def test_sweep_rows_are_the_cli_rows(robots, tmp_path):
    model = robots["ets7"]
    out = tmp_path / "sweep"
    subprocess.run([spacearm_bin(), "sweep", str(ROBOTS / "ets7.urdf"), "--samples", "23",
                    "--seed", "9", "--out", str(out), "--quiet"], check=True, capture_output=True)
    text = (out / "sweep.csv").read_text()
    ours = spacearm.sweep_header(model) + "\n" + "".join(
        spacearm.sweep_rows(model, 9, a, b) for a, b in [(0, 5), (5, 6), (6, 23)])
    assert ours == text
