#!/usr/bin/env bash
# Installs every Debian package edmc needs to build, test and run (idempotent).
# Used by README.md's two commands and by .ci/run. clang-14 and libclang-rt-14-dev (its
# libFuzzer and sanitizer runtimes) build the fuzz harnesses (scripts/fuzz.sh). pybind11-dev and
# python3-dev build the Python module; numpy and pytest run its tests; scipy runs the independent
# D1/D2 checker (scripts/mpeg_check.py). They belong to /usr/bin/python3, which the build uses.
# libtinygltf-dev and nlohmann-json3-dev (header-only) write glTF export and the CLI's JSON;
# node and npm run the Khronos glTF-Validator in a test (tests/export/gltf_validator.sh, which
# installs the validator from npm into the build tree): Debian's nodejs and npm are installed
# only when no npm is on PATH, since a NodeSource node (which bundles npm) conflicts with them.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libdraco-dev draco libeigen3-dev libtinyobjloader-dev libnanoflann-dev
  libmeshoptimizer-dev libstb-dev libglm-dev libtbb-dev libembree-dev
  libglfw3-dev libimgui-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev libopengl-dev libglx-dev libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth fonts-dejavu-core parallel ffmpeg nlohmann-json3-dev
  clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-scipy
  python3-setuptools python3-wheel python3-venv python3-pip
  libtinygltf-dev nlohmann-json3-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

command -v npm >/dev/null || missing+=(nodejs npm)

if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "setup: all packages present" >&2
fi
