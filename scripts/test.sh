#!/usr/bin/env bash
# README command 2: install dependencies, build everything with tests and run them through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-tests -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build-tests -j"$(nproc)"
cd build-tests
# One OpenMP thread per test process: ctest runs nproc tests at once, and spinning OpenMP
# threads on an oversubscribed machine slow a step by orders of magnitude.
OMP_NUM_THREADS=1 ctest --output-on-failure -j"$(nproc)" --timeout 900 "$@"
