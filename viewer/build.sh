#!/bin/sh
# Rebuilds the viewer bundle inlined by crates/viewer into every animation
# page: viewer/src/*.js and three.js (package-lock.json) through esbuild.
# Needs Node and `npm ci` in viewer/; `cargo build` never does. Template
# literals (three.js's shader chunks, the overlay's CSS) are lowered to
# plain strings, so the whole bundle is one line after the header.
set -eu
cd "$(dirname "$0")"
[ -d node_modules ] || npm ci --no-audit --no-fund
out=../crates/viewer/assets/generated/viewer.bundle.js
mkdir -p "$(dirname "$out")"
{
  echo "// generated — do not edit; rebuild with viewer/build.sh (three $(node -p "JSON.parse(require('fs').readFileSync('node_modules/three/package.json')).version"), viewer/src)"
  ./node_modules/.bin/esbuild src/main.js --bundle --minify --format=iife --target=es2019 --legal-comments=none --log-level=warning \
    --supported:template-literal=false
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out ($(wc -c < "$out") bytes)"
