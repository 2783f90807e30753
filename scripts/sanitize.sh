#!/usr/bin/env bash
# Builds the library, the command line and the C++ test suite with AddressSanitizer and UBSan
# into build-asan/ and runs the suite there: any memory error or undefined behaviour fails it.
# (The Python module is left out: a sanitized extension would need the interpreter preloaded.)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPERICONTACT_SANITIZE=ON \
  -DPERICONTACT_BUILD_PYTHON=OFF -DPERICONTACT_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 900
