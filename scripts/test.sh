#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the normal and the sanitizer (ASan + UBSan)
# configurations, and runs every ctest test in both. Exit status non-zero if anything fails.
#
#   scripts/test.sh                 # everything
#   MAGMPC_TEST_LABEL=reference scripts/test.sh   # only tests with that ctest label
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="$(nproc 2>/dev/null || echo 2)"
label_args=()
[ -n "${MAGMPC_TEST_LABEL:-}" ] && label_args=(-L "$MAGMPC_TEST_LABEL")
# MAGMPC_REQUIRE_SHARED=1 (.ci/run sets it): tests that need ../shared fail instead of skipping without it.
shared_args=()
[ "${MAGMPC_REQUIRE_SHARED:-0}" = "1" ] && shared_args=(-DMAGMPC_REQUIRE_SHARED=ON)

"$root/scripts/install-deps.sh"

run_config() {
  local name="$1"; shift
  local dir="$root/build/$name"
  echo "=== [$name] configure and build"
  cmake -S "$root" -B "$dir" -G Ninja "${shared_args[@]}" "$@"
  cmake --build "$dir" -j "$jobs"
  echo "=== [$name] test"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" "${label_args[@]}"
}

run_config release -DCMAKE_BUILD_TYPE=Release
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_config sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAGMPC_SANITIZE=ON -DMAGMPC_BUILD_BENCHMARKS=OFF \
    -DMAGMPC_ALL_CROSSCHECKS=OFF
echo "=== all test configurations passed"
