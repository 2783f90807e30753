#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) into build-fuzz/ and runs each for a
# bounded time (seconds, default 45) on a copy of its seed corpus; fails on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-45}"
scripts/install-dependencies.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPERICONTACT_BUILD_FUZZERS=ON -DPERICONTACT_BUILD_TESTS=OFF \
  -DPERICONTACT_BUILD_BENCHMARKS=OFF -DPERICONTACT_BUILD_PYTHON=OFF > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_case_reader fuzz_case_family \
  fuzz_height_map fuzz_profile_table > /dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
run() {
  local target=$1; shift
  mkdir -p "$work/$target"
  for seeds in "$@"; do cp fuzz/corpus/"$seeds"/* "$work/$target/"; done
  echo "fuzz: $target for $seconds s"
  (cd build-fuzz && ./fuzz/"$target" -max_total_time="$seconds" -max_len=4096 -timeout=20 \
     -rss_limit_mb=2048 -print_final_stats=1 "$work/$target" 2>&1 | tail -12)
}
run fuzz_case_reader case
run fuzz_case_family family
run fuzz_height_map npy csv
run fuzz_profile_table table
echo "fuzz: no findings"
