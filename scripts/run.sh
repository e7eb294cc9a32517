#!/usr/bin/env bash
# The main job: installs what is missing, builds, and solves the Maros–Meszaros test set with the
# reference solver, printing a table next to the published optimal objectives.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
shared="${MAGMPC_SHARED_DIR:-$root/../shared}"

"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build/release" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build/release" -j "$(nproc 2>/dev/null || echo 2)"

testset="$shared/qp-testset"
if [ ! -f "$testset/optima.tsv" ]; then
  echo "run: the Maros–Meszaros set is not at $testset (set MAGMPC_SHARED_DIR)" >&2
  exit 1
fi
"$root/build/release/tests/reference/magmpc-reference" --optima "$testset/optima.tsv" "$testset"/*.QPS
