#!/usr/bin/env bash
# Instruction counts per call, spacearm (the downstream crate of
# benches/downstream, plain `cargo build --release`) and Pinocchio (g++ -O3
# -march=native, the pin/cmeel-eigen install of ../shared/tools/pinocchio-bench),
# under valgrind --tool=callgrind: independent of the machine's load.
#
# usage: benches/callgrind.sh ROBOT.urdf...      (run from the repository root)
# prints one line per robot and kernel: robot kernel Ir_spacearm Ir_pinocchio ratio
# CALLGRIND_KERNELS="rnea_derivatives aba_derivatives" limits the kernels.
# Per-call counts are (Ir(N2) − Ir(N1)) / (N2 − N1), which removes the set-up.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tools=${PINBENCH_TOOLS:-$root/../shared/tools/pinocchio-bench}
work=${PINBENCH_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/pinocchio-bench}
n1=${CALLGRIND_N1:-200}
n2=${CALLGRIND_N2:-1200}
if [ ! -x "$work/venv/bin/python" ]; then
  echo "run $tools/run.sh once first (it installs Pinocchio into $work)" >&2; exit 1
fi
prefix=$("$work/venv/bin/python" -c 'import cmeel, os; print(os.path.join(os.path.dirname(cmeel.__file__), "..", "cmeel.prefix"))')
# Rebuilt when the source's content or the flags changed (a hash beside the binary, not
# the file's time: a fresh checkout is newer than every cached binary).
src_hash=$( (cat "$root/benches/callgrind/pin_count.cpp"; echo no-avx512) | sha256sum | cut -d' ' -f1)
# One binary per source version (worktrees with different versions share $work).
harness="$work/pin_count-${src_hash:0:12}"
if [ ! -x "$harness" ] || [ "$(cat "$harness.sha256" 2>/dev/null)" != "$src_hash" ]; then
  echo "compiling pin_count (a few minutes)..." >&2
  # -mno-avx512f: valgrind (3.19) cannot decode AVX-512 (EVEX) instructions,
  # which -march=native emits on CPUs that have them; Pinocchio keeps AVX2/FMA.
  g++ -O3 -march=native -mno-avx512f -DNDEBUG -std=c++17 -w -g \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    "$root/benches/callgrind/pin_count.cpp" -I"$prefix/include" -I"$prefix/include/eigen3" -o "$harness"
  echo "$src_hash" >"$harness.sha256"
fi
(cd "$root/benches/downstream" && CARGO_TARGET_DIR="$root/target" cargo build --release -q)
ours="$root/target/release/spacearm-downstream-bench"
ir() { # command... -> total instructions
  local out; out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >/dev/null 2>&1
  awk '/^summary:/ {print $2}' "$out"; rm -f "$out"
}
per_call() { # command-prefix -> Ir per call
  local a b; a=$(ir "$@" "$n1"); b=$(ir "$@" "$n2")
  echo $(( (b - a) / (n2 - n1) ))
}
for urdf in "$@"; do
  name=$(basename "$urdf" .urdf)
  model="$work/model-$name.txt"
  "$work/venv/bin/python" "$tools/dump_model.py" "$urdf" > "$model"
  for kernel in ${CALLGRIND_KERNELS:-rnea crba aba rnea_derivatives aba_derivatives jacobians fk rns}; do
    us=$(per_call "$ours" "$urdf" --count "$kernel")
    if [ "$kernel" = rns ]; then pin=-; ratio=-; else
      pin=$(per_call "$harness" "$model" "$kernel")
      ratio=$(awk -v a="$us" -v b="$pin" 'BEGIN {printf "%.3f", a / b}')
    fi
    echo "$name $kernel $us $pin $ratio"
  done
done
