#!/usr/bin/env bash
# Build the libFuzzer target fuzz_scene (clang, -fsanitize=fuzzer,address,undefined) in its own
# build folder and run it for N seconds on a copy of the seed corpus resources/scenes/*.json.
#   scripts/fuzz.sh [SECONDS=600] [extra libFuzzer flags...]
# Needs clang 14 with its runtime libraries (Debian: clang, libclang-rt-14-dev) and, because the
# top-level configure looks for OpenMP with the chosen compiler, libomp-dev:
#   apt-get install -y --no-install-recommends clang libclang-rt-14-dev libomp-dev
# Findings: crash-*/timeout-*/oom-* files in build-fuzz/findings/ (replay one with
#   build-fuzz/fuzz/fuzz_scene build-fuzz/findings/crash-...); the log is build-fuzz/fuzz.log.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN="${1:-600}"
shift || true
BUILD=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEDLAB_FUZZ=ON \
  -DBEDLAB_TESTS=OFF -DBEDLAB_BENCH=OFF -DBEDLAB_WITH_VIEWS=OFF >/dev/null
cmake --build "$BUILD" -j2 --target fuzz_scene
mkdir -p "$BUILD/corpus" "$BUILD/findings"
cp resources/scenes/*.json "$BUILD/corpus/"
# -rss_limit_mb / -timeout: a scene that needs > 2 GB or > 10 s to parse is a finding too.
# halt_on_error=1 so that a UBSan report stops the run and saves the input.
ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
  "$BUILD/fuzz/fuzz_scene" "$BUILD/corpus" -max_total_time="$SECONDS_TO_RUN" -max_len=8192 \
  -rss_limit_mb=2048 -timeout=10 -dict=fuzz/scene.dict -artifact_prefix="$BUILD/findings/" -print_final_stats=1 "$@" \
  2>&1 | tee "$BUILD/fuzz.log"
