#!/usr/bin/env bash
# Set up, build and run every test. This is the README's test command and what CI runs:
#   1. the suite (build/, Release);
#   2. the same suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/);
#   3. the parsers fuzzer for FORMATION_FUZZ_SECONDS (default 60) from tests/fuzz/corpus.
# FORMATION_QUICK=1 stops after step 1 (the inner loop while developing).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
if [[ ${FORMATION_QUICK:-0} == 1 ]]; then exit 0; fi
bash scripts/sanitize.sh
bash scripts/fuzz.sh "${FORMATION_FUZZ_SECONDS:-60}"
