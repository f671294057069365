#!/usr/bin/env bash
# ctest Python.Pytest (label python): the pytest suite against the *installed* package, as a user
# gets it. A fresh venv (system site packages: Debian's numpy and pytest) under WORK, then
#     pip install --no-build-isolation --no-index SOURCE
# with EDMC_BUILD_DIR=BUILD, so setup.py reuses the build tree's module (no second build: venv
# and install cost ~4 CPU-seconds, 13 s wall at load 12), then pytest from WORK (outside the
# source tree, no PYTHONPATH).
#   run_installed.sh SOURCE BUILD WORK PYTHON [PYTEST ARGS...]
set -euo pipefail
src=$1 build=$2 work=$3 python=$4
rm -rf "$work"
mkdir -p "$work"
"$python" -m venv --system-site-packages "$work/venv"
EDMC_BUILD_DIR="$build" "$work/venv/bin/pip" install -q --no-build-isolation --no-index "$src"
cd "$work"
unset PYTHONPATH
EDMC_INSTALLED_PREFIX="$work/venv" "$work/venv/bin/python" -m pytest -q -rs -p no:cacheprovider "$src/tests/python" "${@:5}"
rm -rf "$work"  # kept only when a step fails, to look at
