#!/usr/bin/env bash
# Build the whole test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (-DFORMATION_SANITIZE=ON) in build-asan/ and run it with ctest.
#
#   scripts/sanitize.sh [ctest arguments...]     e.g. scripts/sanitize.sh -R fleets_test
#
# Any report from our code fails the run (-fno-sanitize-recover=all, halt_on_error). Only
# third-party libraries that are not instrumented (MuJoCo, CSDP, Ipopt, OSMesa, libav) get leak
# suppressions, listed below by library; never add one for a frame of our own code.
set -euo pipefail
cd "$(dirname "$0")/.."

# -g1 (functions and line tables, no variables) is all a sanitizer report needs, and it halves the
# instrumented build, the longest step of CI.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORMATION_SANITIZE=ON \
  -DFORMATION_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
cmake --build build-asan -j2

cat > build-asan/lsan.supp <<'SUPP'
# Third-party, uninstrumented libraries only (one line per library, with the reason).
# Mesa's OSMesa keeps per-process driver state (llvmpipe, shader cache) after the context goes.
leak:libOSMesa.so
# fontconfig's font cache, loaded by cairo for PLplot's text and kept for the process.
leak:libfontconfig.so
# libltdl's handles of PLplot's dynamically loaded drivers, never unloaded.
leak:libltdl.so
SUPP

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/build-asan/lsan.supp:print_suppressions=0}
start=$(date +%s)
# Left out: the long checks of the Release suite (scripts/long_tests.regex: the 100-drone flights
# and certificates, the hexagon's LMIs through the CLI, the docs' figures), whose code the small
# fleets exercise here too (each 3 to 5 times slower instrumented), the docs' paths (a text
# check), and the 20-drone ring's Theorem 1 solve (48 s in Release; past the ctest timeout with
# ASan).
long=$(<scripts/long_tests.regex)
ctest --test-dir build-asan --output-on-failure -j2 \
  -E "$long|^docs_|ShippedGainsAreCertifiedForTheirOwnDelayLaw/ring20" "$@"
echo "sanitize.sh: tests passed under ASan+UBSan in $(( $(date +%s) - start )) s"
