#!/usr/bin/env bash
# ctest Export.GltfValidator: `edmc decode --format glb` (plain and --glb-draco) checked by the
# Khronos glTF-Validator, which must report 0 errors for every frame. The validator (npm package
# gltf-validator, pinned) is installed into WORK/validator on first use, never into the tree.
# Exits 77 (ctest: skipped) with a message when node or npm is missing or the install fails.
# usage: gltf_validator.sh EDMC INPUT WORK
set -euo pipefail
edmc=$1 input=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
version=2.0.0-dev.3.10

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "SKIPPED: node and npm are needed to run the glTF-Validator (Debian: apt-get install nodejs npm)"
  exit 77
fi
validator=$work/validator
if [ ! -f "$validator/node_modules/gltf-validator/package.json" ]; then
  mkdir -p "$validator"
  if ! npm install --prefix "$validator" --no-audit --no-fund --no-save --silent "gltf-validator@$version"; then
    echo "SKIPPED: npm could not install gltf-validator@$version (no access to the npm registry?)"
    exit 77
  fi
fi

out=$work/out
rm -rf "$out"
mkdir -p "$out"
"$edmc" encode "$input" -o "$out/s.edm" --frames 0:12 --gof 5 -q
"$edmc" decode "$out/s.edm" -o "$out/glb" --format glb -q
"$edmc" decode "$out/s.edm" -o "$out/glb_draco" --format glb --glb-draco -q
for d in glb glb_draco; do
  n=$(find "$out/$d" -name 'frame_*.glb' | wc -l)
  [ "$n" -eq 12 ] || { echo "FAILED: $d holds $n frames, not 12"; exit 1; }
done
node "$here/gltf_validate.js" "$validator" "$out"/glb/frame_*.glb "$out"/glb_draco/frame_*.glb
