#!/usr/bin/env bash
# Builds the MEX gateway of the MATLAB/Octave package with Octave's
# mkoctfile: bindings/matlab/spacearm_mex.mex, linked with the static C
# library. Usage, from anywhere:
#   bash bindings/matlab/build.sh            # builds the C library first
#   SPACEARM_CAPI_LIB=path/libspacearm_capi.a bash bindings/matlab/build.sh
#   SPACEARM_MEX_OUT=DIR ...                 # writes DIR/spacearm_mex.mex
# Then in Octave: addpath('bindings/matlab'); m = spacearm.Model('robots/ets7.urdf');
# and, for SpaceDyn's own function names on its LP/SV structs (the gateway's
# spacedyn_mex.c part), addpath('bindings/matlab/spacedyn').
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
lib="${SPACEARM_CAPI_LIB:-}"
if [ -z "$lib" ]; then
    (cd "$root" && cargo build -p spacearm-capi --release)
    lib="$root/target/release/libspacearm_capi.a"
fi
if ! command -v mkoctfile >/dev/null 2>&1; then
    echo "error: mkoctfile not found (Debian: apt-get install octave liboctave-dev)" >&2
    exit 1
fi
out="${SPACEARM_MEX_OUT:-$here}"
mkdir -p "$out"
cd "$out"
mkoctfile --mex -I"$root/crates/capi/include" "$here/spacearm_mex.c" "$lib" -lm -ldl -lpthread -o spacearm_mex.mex
rm -f spacearm_mex.o
echo "built $out/spacearm_mex.mex"
