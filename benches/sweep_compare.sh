#!/usr/bin/env bash
# The compute loop of `spacearm sweep` on ETS-VII, two binaries alternated
# (docs/PERFORMANCE.md, section "`spacearm sweep`").
#
# usage: benches/sweep_compare.sh OLD_BIN NEW_BIN [ROUNDS] [SAMPLES]
#        CALLGRIND=1 benches/sweep_compare.sh OLD_BIN NEW_BIN
#
# Wall clock: each round runs OLD then NEW with RAYON_NUM_THREADS=1 and 2,
# `sweep robots/ets7.urdf --samples SAMPLES (default 200000) --out DIR
# --quiet`, and subtracts a `--samples 1000` run of the same binary
# (process start, URDF loading, plotting and the summary), so what is left
# is the compute loop: posture, analysis, CSV formatting and writing. Prints
# postures per second per run and the medians, new/old.
#
# CALLGRIND=1: instructions per posture instead (load-independent), one
# thread, (Ir(20000) − Ir(10000)) / 10000 from valgrind's callgrind (both
# counts above 10 000 postures: the heat maps have the same 50×50 bins, so
# plotting cancels too). Takes a few minutes for an old binary.
set -euo pipefail
old=${1:?usage: OLD_BIN NEW_BIN [ROUNDS] [SAMPLES]}
new=${2:?usage: OLD_BIN NEW_BIN [ROUNDS] [SAMPLES]}
rounds=${3:-3}
samples=${4:-200000}
root=$(cd "$(dirname "$0")/.." && pwd)
robot="$root/robots/ets7.urdf"
tmp=$(mktemp -d)
trap 'rm -r "$tmp"' EXIT

if [ "${CALLGRIND:-0}" = 1 ]; then
  for bin in "$old" "$new"; do
    for n in 10000 20000; do
      RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$n" \
        "$bin" sweep "$robot" --samples "$n" --out "$tmp/out" --quiet >/dev/null 2>&1
    done
    a=$(awk '/^summary:/ {print $2}' "$tmp/cg.10000")
    b=$(awk '/^summary:/ {print $2}' "$tmp/cg.20000")
    echo "$bin: $(( (b - a) / 10000 )) instructions per posture"
  done
  exit 0
fi

python3 - "$old" "$new" "$rounds" "$samples" "$robot" "$tmp" <<'EOF'
import os, statistics, subprocess, sys, time

old, new, rounds, samples, robot, tmp = sys.argv[1:]
rounds, samples = int(rounds), int(samples)


def run(binary, threads, n):
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    cmd = [binary, "sweep", robot, "--samples", str(n), "--out", os.path.join(tmp, "out"), "--quiet"]
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


rate = {(b, t): [] for b in ("old", "new") for t in (1, 2)}
for r in range(rounds):
    for threads in (1, 2):
        for name, binary in (("old", old), ("new", new)):
            loop = run(binary, threads, samples) - run(binary, threads, 1000)
            rate[(name, threads)].append((samples - 1000) / loop)
            print(f"round {r + 1}, {threads} thread(s), {name}: {loop:.2f} s, "
                  f"{rate[(name, threads)][-1]:,.0f} postures/s", flush=True)
for threads in (1, 2):
    o, n = (statistics.median(rate[(k, threads)]) for k in ("old", "new"))
    print(f"{threads} thread(s): median {o:,.0f} -> {n:,.0f} postures/s, {n / o:.2f}x")
EOF
