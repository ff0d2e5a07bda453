#!/usr/bin/env python3
"""Parameter studies that scale out on Ray.

    # the posture sweep of `spacearm sweep`, its sweep.csv byte for byte:
    python examples/python/ray_sweep.py sweep robots/ets7.urdf --samples 100000 \
        --seed 0 --out sweep.csv [--workers 4] [--address auto]

    # Monte Carlo of the ETS-VII Path B base-attitude disturbance over link
    # masses and inertias uncertain by ±10 %:
    python examples/python/ray_sweep.py ets7-mc robots/ets7.urdf --trials 200 \
        --seed 1 --out mc.json [--workers 4] [--address auto]

Without --address, `ray.init()` starts a local cluster of --workers CPUs (a
laptop); with --address (e.g. `auto` on a node of a running cluster, or
`ray://head:10001`) it joins that cluster, whose every node has the spacearm
wheel installed. Usage statistics are off (RAY_USAGE_STATS_ENABLED=0) and no
dashboard is started. Inside a Ray task the Rust thread pool uses one
thread: Ray provides the parallelism.

The sweep: Ray only partitions the sample range; the postures and the CSV
text come from Rust (spacearm.sweep_rows), and the chunks are written in
sample order, so the file is the one `spacearm sweep --seed S --samples N`
writes, whatever the number of workers.

The Monte Carlo: Path A (eq. 17, reactionless hand pitch) on the nominal
robot gives the end posture; each trial scales every link's mass and each
entry of its inertia tensor by independent factors uniform in [0.9, 1.1],
drawn again until the loader accepts the link as physical without a new
warning, then runs Path B (joint space, not reactionless) to that posture
and records the largest base attitude deviation.
"""

import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

import numpy as np  # noqa: E402

import spacearm  # noqa: E402

RUNTIME_ENV = {"env_vars": {"RAYON_NUM_THREADS": "1", "RAY_USAGE_STATS_ENABLED": "0"}}


def start_ray(args):
    try:
        import ray
    except ImportError:
        sys.exit('error: Ray is not installed: pip install "./crates/python[ray]"')
    if args.address:
        ray.init(address=args.address, runtime_env=RUNTIME_ENV, include_dashboard=False,
                 log_to_driver=False)
    else:
        ray.init(num_cpus=args.workers, runtime_env=RUNTIME_ENV, include_dashboard=False,
                 log_to_driver=False)
    return ray


def chunks(first, last, count):
    """[first, last) cut into at most `count` consecutive ranges."""
    size = max(1, math.ceil((last - first) / max(1, count)))
    return [(a, min(a + size, last)) for a in range(first, last, size)]


def run_sweep(args):
    ray = start_ray(args)
    model = spacearm.Model.from_urdf(args.robot)

    @ray.remote
    def rows(model, seed, a, b, frame):
        spacearm.set_num_threads(1)
        return spacearm.sweep_rows(model, seed, a, b, frame)

    ref = ray.put(model)
    parts = chunks(0, args.samples, args.workers * args.chunks_per_worker)
    futures = [rows.remote(ref, args.seed, a, b, args.frame) for a, b in parts]
    with open(args.out, "w", newline="") as f:
        f.write(spacearm.sweep_header(model) + "\n")
        for fut in futures:  # in sample order
            f.write(ray.get(fut))
    ray.shutdown()
    print(f"{args.samples} postures of {model.name} in {len(parts)} Ray tasks: wrote {args.out}")


# -- ETS-VII Monte Carlo ---------------------------------------------------


def _rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def link_inertials(urdf_text):
    """{link: (mass, com (link frame), inertia about the com in link axes)}."""
    out = {}
    for link in ET.fromstring(urdf_text).iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            continue
        origin = inertial.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
        mass = float(inertial.find("mass").get("value"))
        i = {k: float(inertial.find("inertia").get(k, 0.0))
             for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        tensor = np.array([[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]],
                           [i["ixz"], i["iyz"], i["izz"]]])
        r = _rpy_matrix(*rpy)
        out[link.get("name")] = (mass, np.array(xyz), r @ tensor @ r.T)
    return out


def perturbed(model, nominal, rng, spread):
    """`model` with every link's mass and inertia entries scaled by factors in
    [1 - spread, 1 + spread], drawn again until the loader accepts the link
    without a new warning. Returns (model, draws)."""
    draws = 0
    base_warnings = len(model.warnings)
    for link, (mass, com, inertia) in nominal.items():
        if mass <= 0.0:
            continue
        while True:
            draws += 1
            f = rng.uniform(1 - spread, 1 + spread, size=7)
            sym = np.array([[f[1], f[4], f[5]], [f[4], f[2], f[6]], [f[5], f[6], f[3]]])
            try:
                candidate = model.with_link_inertial(link, mass=mass * f[0], com=com,
                                                     inertia=inertia * sym)
            except spacearm.ModelError:
                continue
            if len(candidate.warnings) <= base_warnings:
                model = candidate
                break
    return model, draws


def run_ets7_mc(args):
    ray = start_ray(args)
    model = spacearm.Model.from_urdf(args.robot)
    nominal = spacearm.ets7_run(model)
    q_final = nominal["q_final"]
    links = link_inertials(model.urdf)

    @ray.remote
    def trial(model, seed, k):
        spacearm.set_num_threads(1)
        rng = np.random.default_rng([seed, k])
        m, draws = perturbed(model, links, rng, args.spread)
        b = spacearm.ets7_path_b(m, q_final)
        return {"trial": k, "draws": draws, "total_mass": m.total_mass,
                "max_attitude_deviation_deg": b["max_attitude_deviation_deg"],
                "final_attitude_deg": b["final_attitude_deg"]}

    ref = ray.put(model)
    results = ray.get([trial.remote(ref, args.seed, k) for k in range(args.trials)])
    ray.shutdown()
    dev = np.array([r["max_attitude_deviation_deg"] for r in results])
    summary = {
        "robot": model.name,
        "trials": args.trials,
        "seed": args.seed,
        "spread": args.spread,
        "nominal_path_b_max_attitude_deviation_deg": nominal["path_b"]["max_attitude_deviation_deg"],
        "nominal_path_a_max_attitude_deviation_deg": nominal["path_a"]["max_attitude_deviation_deg"],
        "max_attitude_deviation_deg": {
            "mean": float(dev.mean()), "std": float(dev.std(ddof=1)) if len(dev) > 1 else 0.0,
            "min": float(dev.min()), "max": float(dev.max()),
            "p05": float(np.percentile(dev, 5)), "p50": float(np.percentile(dev, 50)),
            "p95": float(np.percentile(dev, 95)),
        },
        "trials_detail": results,
    }
    with open(args.out, "w") as f:
        json.dump(summary, f, indent=1)
    s = summary["max_attitude_deviation_deg"]
    print(f"ETS-VII Path B over {args.trials} robots (±{100 * args.spread:g} % masses/inertias): "
          f"max base attitude deviation {s['mean']:.4f} ± {s['std']:.4f} deg "
          f"(5-95 %: {s['p05']:.4f} .. {s['p95']:.4f}; nominal "
          f"{summary['nominal_path_b_max_attitude_deviation_deg']:.4f}); wrote {args.out}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="study", required=True)
    for name in ("sweep", "ets7-mc"):
        s = sub.add_parser(name)
        s.add_argument("robot")
        s.add_argument("--seed", type=int, default=0)
        s.add_argument("--out", required=True)
        s.add_argument("--workers", type=int, default=2,
                       help="CPUs of the local cluster (ignored with --address)")
        s.add_argument("--address", default=None, help="join this Ray cluster (e.g. auto)")
    sw = sub.choices["sweep"]
    sw.add_argument("--samples", type=int, required=True)
    sw.add_argument("--frame", default=None, help="task frame (default: the last frame)")
    sw.add_argument("--chunks-per-worker", type=int, default=4)
    mc = sub.choices["ets7-mc"]
    mc.add_argument("--trials", type=int, default=100)
    mc.add_argument("--spread", type=float, default=0.10)
    args = p.parse_args(argv)
    if getattr(args, "samples", 1) < 1:
        p.error("--samples must be at least 1")
    (run_sweep if args.study == "sweep" else run_ets7_mc)(args)


if __name__ == "__main__":
    main()
