#!/usr/bin/env bash
# The whole timing comparison with Pinocchio, alternating the two sides in
# one sitting: every robot, every kernel, medians over the rounds.
#
# usage: benches/compare_pinocchio.sh [ROUNDS]     (run from the repository root; default 5)
#
# spacearm side: benches/downstream, a separate crate depending on spacearm
# by path, built with the plain `cargo build --release` (no LTO, no
# target-cpu flags). Pinocchio side: ../shared/tools/pinocchio-bench/run.sh
# (g++ -O3 -march=native). Robots: robots/ets7.urdf, robots/ur5.urdf, the
# xArm7 of example-robot-data (found through $SPACEARM_PYTHON or the venv at
# target/pinocchio-venv) and serial chains of 24, 48 and 96 bodies written by
# benches/chain_urdf.py (96: the n = 96 target of the eq. 17 command,
# `rns_us`). Prints a markdown table: medians (µs per call),
# the ratio spacearm/Pinocchio of the medians and the range of the per-round
# ratios. Raw lines go to target/compare_pinocchio/raw.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-5}
tools=${PINBENCH_TOOLS:-$root/../shared/tools/pinocchio-bench}
out="$root/target/compare_pinocchio"
mkdir -p "$out"
py=${SPACEARM_PYTHON:-$root/target/pinocchio-venv/bin/python}
xarm=$("$py" -c 'import os, cmeel; p = os.path.join(os.path.dirname(cmeel.__file__), "..", "cmeel.prefix", "share", "example-robot-data", "robots", "xarm_description", "urdf", "xarm7.urdf"); print(os.path.realpath(p))' 2>/dev/null || true)
for n in 24 48 96; do python3 "$root/benches/chain_urdf.py" "$n" > "$out/chain$n.urdf"; done
robots=("$root/robots/ets7.urdf" "$root/robots/ur5.urdf")
if [ -n "$xarm" ] && [ -f "$xarm" ]; then robots+=("$xarm"); else echo "no example-robot-data: xArm7 skipped" >&2; fi
robots+=("$out/chain24.urdf" "$out/chain48.urdf" "$out/chain96.urdf")
(cd "$root/benches/downstream" && CARGO_TARGET_DIR="$root/target" cargo build --release -q)
ours="$root/target/release/spacearm-downstream-bench"
raw="$out/raw.txt"; : > "$raw"
for r in $(seq 1 "$rounds"); do
  for urdf in "${robots[@]}"; do
    name=$(basename "$urdf" .urdf)
    "$tools/run.sh" "$urdf" | awk -v n="$name" -v r="$r" '/_us / {print "pin", n, r, $1, $2}' >> "$raw"
    "$ours" "$urdf" | python3 -c '
import json, sys
d = json.load(sys.stdin)
for k, v in d.items():
    if k.endswith("_us"): print("ours", sys.argv[1], sys.argv[2], k, v)' "$name" "$r" >> "$raw"
  done
  echo "round $r of $rounds done" >&2
done
python3 - "$raw" <<'PY'
import collections, statistics, sys
vals = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    side, robot, r, key, v = line.split()
    vals[(side, robot, key)][r] = float(v)
robots = list(dict.fromkeys(k[1] for k in vals))
print("| robot | kernel | Pinocchio µs | spacearm µs | ratio | ratio range |")
print("|---|---|---:|---:|---:|---|")
for robot in robots:
    for key, label in [("rnea_us", "RNEA"), ("crba_us", "CRBA"), ("aba_us", "ABA"), ("jacobians_us", "joint Jacobians")]:
        p, o = vals.get(("pin", robot, key)), vals.get(("ours", robot, key))
        if not p or not o:
            continue
        per = sorted(o[r] / p[r] for r in o if r in p)
        mp, mo = statistics.median(p.values()), statistics.median(o.values())
        print(f"| {robot} | {label} | {mp:.3f} | {mo:.3f} | **{mo / mp:.2f}** | {per[0]:.2f}–{per[-1]:.2f} |")
    o = vals.get(("ours", robot, "rns_us"))
    if o:
        print(f"| {robot} | RNS eq. 17 command | — | {statistics.median(o.values()):.3f} | | |")
PY
