#!/usr/bin/env bash
# The whole timing comparison with Pinocchio, alternating the two sides in
# one sitting: every robot, every kernel, medians over the rounds.
#
# usage: benches/compare_pinocchio.sh [ROUNDS] [ROBOT.urdf...]
#        (run from the repository root; default 9 rounds, the five robots below)
#
# spacearm side: benches/downstream, a separate crate depending on spacearm
# by path, built with the plain `cargo build --release` (no LTO, no
# target-cpu flags). Pinocchio side: the `pinbench` binary of
# ../shared/tools/pinocchio-bench (g++ -O3 -march=native; run.sh installs and
# compiles it on first use), called directly on a model dump of its own per
# robot. Robots: robots/ets7.urdf, robots/ur5.urdf, the xArm7 of
# example-robot-data (found through $SPACEARM_PYTHON or the venv at
# target/pinocchio-venv) and serial chains of 24, 48 and 96 bodies written by
# benches/chain_urdf.py (96: the n = 96 target of the eq. 17 command,
# `rns_us`).
#
# Protocol. A process of either side runs in one of two speed modes for its
# whole life (docs/PERFORMANCE.md, "the slow mode"), so one process is one
# sample: every round runs one fresh process of each side per robot, back to
# back, and the order of the two swaps every round (odd rounds spacearm
# first, even rounds Pinocchio first), so that neither side always follows
# the other. Printed: the medians over the rounds of each side (µs per call),
# the ratio spacearm/Pinocchio of the medians (the figure to quote), the
# median of the per-round ratios and their range (min–max). Raw lines go to
# target/compare_pinocchio/raw.txt, the load average before and after to
# the first and last lines of the table's footer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-9}
shift || true
tools=${PINBENCH_TOOLS:-$root/../shared/tools/pinocchio-bench}
work=${PINBENCH_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/pinocchio-bench}
out="$root/target/compare_pinocchio"
mkdir -p "$out"
if [ "$#" -gt 0 ]; then
  robots=("$@")
else
  py=${SPACEARM_PYTHON:-$root/target/pinocchio-venv/bin/python}
  xarm=$("$py" -c 'import os, cmeel; p = os.path.join(os.path.dirname(cmeel.__file__), "..", "cmeel.prefix", "share", "example-robot-data", "robots", "xarm_description", "urdf", "xarm7.urdf"); print(os.path.realpath(p))' 2>/dev/null || true)
  for n in 24 48 96; do python3 "$root/benches/chain_urdf.py" "$n" > "$out/chain$n.urdf"; done
  robots=("$root/robots/ets7.urdf" "$root/robots/ur5.urdf")
  if [ -n "$xarm" ] && [ -f "$xarm" ]; then robots+=("$xarm"); else echo "no example-robot-data: xArm7 skipped" >&2; fi
  robots+=("$out/chain24.urdf" "$out/chain48.urdf" "$out/chain96.urdf")
fi
(cd "$root/benches/downstream" && CARGO_TARGET_DIR="$root/target" cargo build --release -q)
# A copy: the binary under test stays the same for the whole sitting even if
# target/ is rebuilt meanwhile.
ours="$out/spacearm-downstream-bench"
cp "$root/target/release/spacearm-downstream-bench" "$ours"
# Pinocchio: install and compile once through run.sh, then one model dump per
# robot (run.sh itself rewrites one shared model.txt on every call).
if [ ! -x "$work/pinbench" ] || [ "$tools/pinbench.cpp" -nt "$work/pinbench" ]; then
  "$tools/run.sh" "${robots[0]}" > /dev/null
fi
for urdf in "${robots[@]}"; do
  "$work/venv/bin/python" "$tools/dump_model.py" "$urdf" > "$out/pin-model-$(basename "$urdf" .urdf).txt"
done
raw="$out/raw.txt"; : > "$raw"
run_ours() { # robot-name round urdf
  "$ours" "$3" | python3 -c '
import json, sys
d = json.load(sys.stdin)
for k, v in d.items():
    if k.endswith("_us"): print("ours", sys.argv[1], sys.argv[2], k, v)' "$1" "$2" >> "$raw"
}
run_pin() { # robot-name round
  "$work/pinbench" "$out/pin-model-$1.txt" | awk -v n="$1" -v r="$2" '/_us / {print "pin", n, r, $1, $2}' >> "$raw"
}
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq 1 "$rounds"); do
  for urdf in "${robots[@]}"; do
    name=$(basename "$urdf" .urdf)
    if [ $((r % 2)) -eq 1 ]; then run_ours "$name" "$r" "$urdf"; run_pin "$name" "$r"
    else run_pin "$name" "$r"; run_ours "$name" "$r" "$urdf"; fi
  done
  echo "round $r of $rounds done (load $(cut -d' ' -f1 /proc/loadavg))" >&2
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)
python3 - "$raw" "$rounds" "$load0" "$load1" <<'PY'
import collections, statistics, sys
vals = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    side, robot, r, key, v = line.split()
    vals[(side, robot, key)][r] = float(v)
robots = list(dict.fromkeys(k[1] for k in vals))
print("| robot | kernel | Pinocchio µs | spacearm µs | ratio of medians | median ratio | ratio range |")
print("|---|---|---:|---:|---:|---:|---|")
for robot in robots:
    for key, label in [("rnea_us", "RNEA"), ("crba_us", "CRBA"), ("aba_us", "ABA"), ("jacobians_us", "joint Jacobians"),
                       ("rnea_derivatives_us", "RNEA derivatives"), ("aba_derivatives_us", "ABA derivatives")]:
        p, o = vals.get(("pin", robot, key)), vals.get(("ours", robot, key))
        if not p or not o:
            continue
        per = sorted(o[r] / p[r] for r in o if r in p)
        mp, mo = statistics.median(p.values()), statistics.median(o.values())
        print(f"| {robot} | {label} | {mp:.3f} | {mo:.3f} | **{mo / mp:.2f}** | {statistics.median(per):.2f} | {per[0]:.2f}–{per[-1]:.2f} |")
    o = vals.get(("ours", robot, "rns_us"))
    if o:
        print(f"| {robot} | RNS eq. 17 command | — | {statistics.median(o.values()):.3f} | | | |")
print(f"\n{sys.argv[2]} rounds, order swapped every round; load average {sys.argv[3]} before, {sys.argv[4]} after.")
PY
