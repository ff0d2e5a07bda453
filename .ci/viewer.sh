#!/usr/bin/env bash
# The viewer stage of CI: Debian's chromium, the viewer's npm packages
# (package-lock.json), then the real-browser test crates/cli/tests/viewer_browser.rs.
#
#   bash .ci/viewer.sh --prepare   only install (can run in the background)
#   bash .ci/viewer.sh --test      only run the browser test
#   bash .ci/viewer.sh             both
#
# Prints the time of each stage. With CI=true the test fails (not skips)
# when the browser is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-all}"
CHROMIUM_VERSION="156.0.8078.149-1~deb12u1"
stage() {
  local name="$1"; shift
  local t0=$SECONDS
  "$@"
  echo "viewer stage ${name}: $((SECONDS - t0)) s"
}
prepare_browser() {
  if [ ! -x /usr/bin/chromium ]; then
    # .ci/octave.sh runs apt at the same time: wait for the dpkg lock
    # instead of failing on it.
    local lock=(-o DPkg::Lock::Timeout=900)
    apt-get "${lock[@]}" update -qq
    # Pinned to the version this was tested with; if the mirror has moved on,
    # the version Debian serves now (printed below).
    DEBIAN_FRONTEND=noninteractive apt-get "${lock[@]}" install -y -qq "chromium=$CHROMIUM_VERSION" >/dev/null \
      || { echo "chromium $CHROMIUM_VERSION not served; installing Debian's current chromium"; \
           DEBIAN_FRONTEND=noninteractive apt-get "${lock[@]}" install -y -qq chromium >/dev/null; }
  fi
  /usr/bin/chromium --version
}
prepare_npm() {
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error)
}
run_test() {
  cargo test --release -p spacearm-cli --test viewer_browser -- --nocapture
}
case "$mode" in
  --prepare) stage chromium prepare_browser; stage npm prepare_npm ;;
  --test) stage browser-test run_test ;;
  all) stage chromium prepare_browser; stage npm prepare_npm; stage browser-test run_test ;;
  *) echo "usage: $0 [--prepare|--test]" >&2; exit 2 ;;
esac
