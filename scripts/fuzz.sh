#!/usr/bin/env bash
# Build the parsers fuzzer (tests/fuzz/parsers_fuzzer.cc) with clang, libFuzzer, ASan and UBSan in
# build-fuzz/, then fuzz for SECONDS (default 60) from the seed corpus tests/fuzz/corpus.
#
#   scripts/fuzz.sh [SECONDS] [libFuzzer flags...]    e.g. scripts/fuzz.sh 300 -jobs=2
#   scripts/fuzz.sh --minimise                        merge build-fuzz/corpus into a minimal
#                                                     tests/fuzz/corpus (keeps the seed_* files)
#
# New inputs go to build-fuzz/corpus (never into the source tree); a crash, hang or sanitizer
# report stops the run with a non-zero status and leaves the input in build-fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=build-fuzz
CXX=${FUZZ_CXX:-clang++-14}
FLAGS=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=all -Isrc -Itests -isystem /usr/include/eigen3
       -DFORMATION_SOURCE_DIR=\"$PWD\")
mkdir -p "$BUILD/obj" "$BUILD/corpus" "$BUILD/artifacts"
# The standard drone compiled in, generated as CMake does (src/fleet/standard_drone.cmake).
drone_cc="$BUILD/standard_drone.cc"
if [[ ! -f $drone_cc || models/drone.xml -nt $drone_cc || src/fleet/standard_drone.cc.in -nt $drone_cc ]]; then
  cmake -DFORMATION_STANDARD_DRONE_CC="$PWD/$drone_cc" -P src/fleet/standard_drone.cmake
fi
SOURCES=(src/base/parse.cc src/fleet/gains.cc src/network/link.cc src/network/network.cc
         src/fleet/graph.cc src/fleet/model.cc src/base/demand.cc src/base/atomic_file.cc
         src/fleet/fleet_generator.cc src/fleet/safety_spec.cc src/fleet/slot_assignment.cc src/fleet/events.cc src/base/format.cc "$drone_cc"
         tests/fuzz/parsers_fuzzer.cc)

# Incremental build: recompile a source when it or any header under src/ is newer.
objects=()
newest_header=$(ls -t src/*/*.h | head -1)
for source in "${SOURCES[@]}"; do
  object="$BUILD/obj/$(echo "$source" | tr / _).o"
  objects+=("$object")
  if [[ ! -f $object || $source -nt $object || $newest_header -nt $object ]]; then
    echo "fuzz.sh: compiling $source"
    # The fuzzer's own flag only where main() lives; the rest need the coverage instrumentation.
    if [[ $source == tests/fuzz/* ]]; then
      "$CXX" "${FLAGS[@]}" -c "$source" -o "$object"
    else
      "$CXX" "${FLAGS[@]/-fsanitize=fuzzer,address,undefined/-fsanitize=fuzzer-no-link,address,undefined}" \
        -c "$source" -o "$object"
    fi
  fi
done
binary="$BUILD/parsers_fuzzer"
if [[ ! -f $binary ]] || [[ -n $(find "${objects[@]}" -newer "$binary") ]]; then
  "$CXX" "${FLAGS[@]}" "${objects[@]}" -lmujoco -o "$binary"
fi

# MuJoCo (libmujoco.so) is not instrumented; it is not suppressed either: any report counts.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

if [[ ${1:-} == --minimise ]]; then
  # The hand-written seeds (seed_*) stay; the rest is replaced by a minimal covering set.
  fresh=$(mktemp -d)
  "$binary" -merge=1 "$fresh" tests/fuzz/corpus "$BUILD/corpus"
  find tests/fuzz/corpus -type f ! -name 'seed_*' -delete
  for input in "$fresh"/*; do
    [[ -e tests/fuzz/corpus/$(basename "$input") ]] || cp "$input" tests/fuzz/corpus/
  done
  rm -rf "$fresh"
  echo "fuzz.sh: tests/fuzz/corpus now holds $(ls tests/fuzz/corpus | wc -l) inputs"
  exit 0
fi

seconds=${1:-60}
shift || true
start=$(date +%s)
"$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1 "$@" "$BUILD/corpus" tests/fuzz/corpus
echo "fuzz.sh: no crash, hang or sanitizer report in $(( $(date +%s) - start )) s"
