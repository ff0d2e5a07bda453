"""Shared fixtures of the spacearm Python tests.

A missing dependency (Pinocchio, example-robot-data, Ray, the `spacearm`
binary) skips the tests that need it with the reason printed, except under
CI=true, where it fails them.
"""

import os
import pathlib
import shutil

import numpy as np
import pytest

import spacearm

ROOT = pathlib.Path(__file__).resolve().parents[3]
ROBOTS = ROOT / "robots"
SHIPPED = ["ets7", "planar_2link", "dual_arm", "ur5", "iiwa7"]
IN_CI = os.environ.get("CI") == "true"


def need(what, why):
    """Skip (fail under CI=true) because `what` is missing."""
    msg = f"{what} is not available: {why}"
    if IN_CI:
        pytest.fail(msg + " (CI=true: a missing dependency is a failure)")
    pytest.skip(msg)


def spacearm_bin():
    """The `spacearm` binary of this checkout (SPACEARM_BIN, or
    target/release/spacearm, or target/debug/spacearm)."""
    env = os.environ.get("SPACEARM_BIN")
    candidates = [pathlib.Path(env)] if env else [
        ROOT / "target" / "release" / "spacearm", ROOT / "target" / "debug" / "spacearm"]
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c)
    found = shutil.which("spacearm") if not env else None
    if found:
        return found
    need("the spacearm binary", "build it with `cargo build --release -p spacearm-cli` "
         "or set SPACEARM_BIN")


@pytest.fixture(scope="session")
def robots():
    return {name: spacearm.Model.from_urdf(ROBOTS / f"{name}.urdf") for name in SHIPPED}


def random_state(model, rng, n_states=None, rotation=False):
    """A random state (or batch): base pose and twist, q within ±1.5, rates."""
    n = model.dof
    lead = () if n_states is None else (n_states,)
    quat = rng.normal(size=lead + (4,))
    kw = {}
    if rotation:
        kw["base_rotation"] = spacearm.State(np.zeros(n), base_quaternion=quat).base_rotation
    else:
        kw["base_quaternion"] = quat
    return spacearm.State(
        rng.uniform(-1.5, 1.5, size=lead + (n,)), rng.normal(size=lead + (n,)),
        base_position=rng.normal(size=lead + (3,)),
        base_velocity=rng.normal(size=lead + (3,)),
        base_angular_velocity=rng.normal(size=lead + (3,)), **kw)
