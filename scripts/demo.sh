#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the main job on the bundled CesiumMan sequence:
# encode, decode and evaluate it, printing bpvf and RMSE.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
./build/app/edmc encode assets/cesiumman -o out/cesiumman.edm -y "$@"
./build/app/edmc info out/cesiumman.edm | head -8
./build/app/edmc decode out/cesiumman.edm -o out/cesiumman_decoded -y
./build/app/edmc eval assets/cesiumman out/cesiumman.edm --json out/cesiumman_eval.json -y | tail -5
