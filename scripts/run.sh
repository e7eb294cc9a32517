#!/usr/bin/env bash
# The main job: installs what is missing, builds (which generates every solver from its spec), solves the
# Maros–Meszaros test set with the reference solver (table next to the published optima), then runs the
# generated RodBot solver against the reference solver on the host and, in QEMU, on the Cortex-M4F.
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
echo "=== Reference solver on the Maros–Meszaros set"
"$root/build/release/tests/reference/magmpc-reference" --optima "$testset/optima.tsv" "$testset"/*.QPS

bin="$root/build/release/tests/crosscheck"
echo
echo "=== Generated RodBot solver (examples/rodbot/rodbot_mpc.yaml, float32, N = 4) on the host"
# A failing instance is listed and reported, not hidden; the demo goes on to the target run.
"$bin/rodbot_mpc_crosscheck" --cases 200 --seed 7 ||
  echo "run: the host cross-check reported failing instances (FAIL lines above)"
echo
echo "=== The same solver on the Cortex-M4F (QEMU netduinoplus2, instruction counts from TIM2 under -icount)"
"$bin/rodbot_mpc_crosscheck" --cases 200 --seed 7 --qemu "$root/build/release/target/rodbot_mpc_target.elf" ||
  echo "run: the target cross-check reported failing instances (FAIL lines above)"
