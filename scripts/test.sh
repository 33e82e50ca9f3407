#!/usr/bin/env bash
# Set up, build and run every test. This is the README's test command and what CI runs:
#   1. the suite (build/, Release): the plain suite, then the long checks, each of whose tests
#      takes ten seconds or more (scripts/long_tests.regex: the 100-drone flights and
#      certificates, the hexagon's LMIs through the CLI, the docs' figures, the analysis again
#      under forced OpenBLAS kernels);
#   2. the same suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), less the
#      long flights and solves that step 1 runs (scripts/sanitize.sh says which);
#   3. the parsers fuzzer for FORMATION_FUZZ_SECONDS (default 60) from tests/fuzz/corpus.
# FORMATION_QUICK=1 stops after step 1 (the inner loop while developing). Each step prints its
# wall time, so that CI's log is the budget's breakdown.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
lap() {
  echo "test.sh: $1 took $(($(date +%s) - start)) s"
  start=$(date +%s)
}
bash scripts/setup.sh
lap "setup"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
lap "the Release build"
long=$(<scripts/long_tests.regex)
ctest --test-dir build --output-on-failure -j2 -E "$long"
lap "the plain suite"
ctest --test-dir build --output-on-failure -j2 -R "$long"
lap "the long checks (Release only)"
if [[ ${FORMATION_QUICK:-0} == 1 ]]; then exit 0; fi
bash scripts/sanitize.sh
lap "the ASan+UBSan build and suite"
bash scripts/fuzz.sh "${FORMATION_FUZZ_SECONDS:-60}"
lap "the fuzzer's build and run"
