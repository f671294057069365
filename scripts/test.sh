#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the whole test suite. README.md and .ci/run call this.
#  1. every GoogleTest suite (codec, cli, render, studio) through ctest, Release build in ./build;
#  2. the studio's worker-thread encode/cancel test again under ThreadSanitizer (./build-tsan).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900

echo "== ThreadSanitizer: studio worker (encode and cancel on a worker thread)"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDMC_SANITIZE=thread -DEDMC_BUILD_BENCH=OFF >/dev/null
cmake --build build-tsan --target test_worker -j"$(nproc)"
# setarch -R: TSan's shadow memory needs the fixed layout that address randomisation can break.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" setarch "$(uname -m)" -R ./build-tsan/tests/test_worker
