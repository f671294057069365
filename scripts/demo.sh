#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the main job: edmc-studio on the bundled CesiumMan
# sequence. The studio encodes it (I-frames + ED P-frames) on start and shows source, predicted
# and error views. Without a display it falls back to its headless mode, says so, and writes a
# screenshot (out/studio.png) instead; the CLI round trip below prints bpvf and RMSE either way.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
ENCODE=(--gof 10 --nodes 40 --rt adaptive)
./build/app/edmc encode assets/cesiumman -o out/cesiumman.edm -y --quiet "${ENCODE[@]}"
./build/app/edmc eval assets/cesiumman out/cesiumman.edm --json out/cesiumman_eval.json -y | tail -4
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/app/studio/edmc-studio assets/cesiumman --encode "${ENCODE[@]}" "$@"
fi
./build/app/studio/edmc-studio assets/cesiumman --encode "${ENCODE[@]}" --screenshot out/studio.png --frame 12 "$@"
echo "no display: wrote out/studio.png (open it, or run this on a desktop for the interactive studio)"
