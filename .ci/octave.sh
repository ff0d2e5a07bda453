#!/usr/bin/env bash
# Installs Debian's Octave (octave-cli, and liboctave-dev for mkoctfile) for
# the Octave suite of bindings/matlab (crates/capi/tests/octave.rs), unless
# it is there. Run by .ci/run in the background; apt may be busy with the
# viewer's chromium install at the same time, so the lock is waited for and
# a failed attempt is retried.
set -uo pipefail
if command -v octave-cli >/dev/null 2>&1 && command -v mkoctfile >/dev/null 2>&1; then
    octave-cli --version | head -n 1
    exit 0
fi
for attempt in 1 2 3 4 5; do
    if apt-get -o DPkg::Lock::Timeout=900 update -qq \
        && DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 \
            install -y -qq octave liboctave-dev >/dev/null; then
        octave-cli --version | head -n 1
        exit 0
    fi
    echo "apt-get attempt $attempt failed; retrying in 30 s"
    sleep 30
done
echo "error: could not install octave and liboctave-dev" >&2
exit 1
