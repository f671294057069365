#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang++-14, ASan and UBSan in ./build-fuzz,
# and runs each for SECONDS (default 60) on a copy of its committed seed corpus.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]     TARGET: stream, obj, ply (default all)
# A crash stops the run with libFuzzer's report and leaves the input as build-fuzz/crash-*;
# reproduce with ./build-fuzz/tests/fuzz/fuzz_<target> <file>. New inputs the fuzzer finds go to
# build-fuzz/corpus/<target> (not committed), so later runs continue from them. Inputs that once
# crashed a harness live in tests/fuzz/regressions/<target> and start every run too.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(stream obj ply)

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=all" \
  -DEDMC_SANITIZE="address,undefined,fuzzer-no-link" \
  -DEDMC_BUILD_FUZZ=ON -DEDMC_BUILD_STUDIO=OFF -DEDMC_BUILD_TESTS=OFF -DEDMC_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

failed=0
for t in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$t"
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$t"/* tests/fuzz/regressions/"$t"/* "$corpus"/ 2>/dev/null || true
  log="build-fuzz/fuzz_$t.log"
  echo "== fuzz_$t: ${seconds} s (log: $log)"
  # -rss_limit_mb: a reader that allocates what a header claims fails here, not in the OOM killer.
  if (cd build-fuzz && ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1" \
      ./tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -max_len=65536 \
        -print_final_stats=1 "corpus/$t") >"$log" 2>&1; then
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+ *DONE" "$log" || true
  else
    echo "fuzz_$t FAILED:"; tail -n 60 "$log"; failed=1
  fi
done
exit "$failed"
