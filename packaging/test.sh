#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs every test: engine GoogleTests, GUI tests
# headless under Xvfb, the CLI smoke tests, and the readers' bad-input tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer. Exit code 0 only when all pass.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
JOBS=${JOBS:-$(nproc)}

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DEXO_WARNINGS_AS_ERRORS=ON
cmake --build build -j "$JOBS"
xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --test-dir build --output-on-failure -j "$JOBS" --timeout 900

# The readers and signal code once more with ASan + UBSan (engine only, no GUI). Warnings are
# enforced as errors by the release build above; under the sanitizers GCC 12 reports false
# maybe-uninitialized warnings inside libstdc++ (<regex>), so they are not errors here.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEXO_SANITIZE=ON \
  -DEXO_BUILD_GUI=OFF -DEXO_BUILD_BENCHMARKS=OFF -DEXO_WARNINGS_AS_ERRORS=OFF
cmake --build build-asan -j "$JOBS" --target exo_sanitized_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L sanitize
