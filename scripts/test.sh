#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the whole test suite. README.md and .ci/run call this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900
