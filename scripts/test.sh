#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the whole test suite. README.md and .ci/run call this.
#  1. every GoogleTest suite (codec, cli, render, studio) through ctest, Release build in ./build,
#     with the Python module's pytest suite (label python) and the install test (label install:
#     cmake --install into a scratch prefix, a consumer built against it, shared and static);
#  2. the studio's worker-thread encode/cancel test again under ThreadSanitizer (./build-tsan);
#  3. the codec and CLI suites again under AddressSanitizer + UBSan, no recovery (./build-asan);
#  4. each libFuzzer harness for EDMC_FUZZ_SECONDS (default 30) with ASan + UBSan (./build-fuzz).
# docs/hardening.md gives what each step costs on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900

echo "== ThreadSanitizer: studio worker (encode and cancel on a worker thread)"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDMC_SANITIZE=thread -DEDMC_BUILD_BENCH=OFF \
  -DEDMC_BUILD_PYTHON=OFF >/dev/null
cmake --build build-tsan --target test_worker -j"$(nproc)"
# setarch -R: TSan's shadow memory needs the fixed layout that address randomisation can break.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" setarch "$(uname -m)" -R ./build-tsan/tests/test_worker

echo "== AddressSanitizer + UndefinedBehaviorSanitizer: codec and CLI suites"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDMC_SANITIZE=address,undefined \
  -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=all" -DEDMC_BUILD_STUDIO=OFF -DEDMC_BUILD_BENCH=OFF \
  -DEDMC_BUILD_PYTHON=OFF -DEDMC_BUILD_SHARED=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1" \
  ctest --test-dir build-asan -L "codec|cli" --output-on-failure -j"$(nproc)" --timeout 1800

echo "== libFuzzer: stream, OBJ and PLY harnesses, ${EDMC_FUZZ_SECONDS:-30} s each"
bash scripts/fuzz.sh "${EDMC_FUZZ_SECONDS:-30}"
