#!/usr/bin/env bash
# The Python package: a fresh virtual environment with pinned tools, the
# wheel built from this checkout (maturin, through pip), and its pytest
# suite.
#
#   bash .ci/python.sh             # all three steps
#   bash .ci/python.sh --prepare   # the venv and the pinned packages (no build)
#   bash .ci/python.sh --install   # pip install ./crates/python[ray] into it
#   bash .ci/python.sh --test      # pytest crates/python/tests
#
# The venv is target/python-venv (SPACEARM_PY_VENV for crates/cli/tests/python_package.rs).
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="$PWD/target/python-venv"
PACKAGES="maturin==1.16.0 pytest==9.2.0 numpy==2.4.6 pin==4.1.0 example-robot-data==6.0.0 ray==2.60.0"
export RAY_USAGE_STATS_ENABLED=0

prepare() {
    rm -rf "$VENV"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q --disable-pip-version-check $PACKAGES
}

install() {
    # No build isolation: the pinned maturin of the venv builds the wheel
    # (cargo, release profile, the workspace's target directory).
    export PATH="$VENV/bin:$PATH"
    "$VENV/bin/pip" install -q --disable-pip-version-check --no-build-isolation \
        --force-reinstall --no-deps "./crates/python[ray]"
    "$VENV/bin/python" -c "import spacearm; print('spacearm', spacearm.__version__, 'installed')"
}

run_tests() {
    if [ -z "${SPACEARM_BIN:-}" ]; then
        cargo build --release -p spacearm-cli
        export SPACEARM_BIN="$PWD/target/release/spacearm"
    fi
    "$VENV/bin/python" -m pytest -q -rs crates/python/tests
}

case "${1:-all}" in
    --prepare) prepare ;;
    --install) install ;;
    --test) run_tests ;;
    all) prepare; install; run_tests ;;
    *) echo "usage: $0 [--prepare|--install|--test]" >&2; exit 2 ;;
esac
