#!/usr/bin/env bash
# The main job: installs what is missing, builds (which generates the RodBot solvers and the MFG-100 coil
# mapping from their specs), runs the paper's two experiments in closed-loop simulation over 20 noise seeds
# (at 1 Hz as in the paper, and the fast-replanning variant at 10 Hz, also with input-rate terms) and the loop once more with the coil
# driver firmware in QEMU in the loop (and the obstacle on its planned detour), prints the metric table next to the paper's figures and writes the
# plots to results/. Then the supporting checks: the MFG-100 field capacity,
# the reference solver on the Maros–Meszaros set, and the RodBot solver against the reference solver on the
# host and on the Cortex-M4F in QEMU.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
shared="${MAGMPC_SHARED_DIR:-$root/../shared}"
seeds="${MAGMPC_SEEDS:-20}"
moving_seeds="${MAGMPC_MOVING_SEEDS:-50}"  # the moving-obstacle scenarios (docs/simulation.md)

"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build/release" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAGMPC_SHARED_DIR="$shared"
cmake --build "$root/build/release" -j "$(nproc 2>/dev/null || echo 2)"

sim="$root/build/release/examples/rodbot/sim"
out="$root/results"
mkdir -p "$out"
echo "=== Closed-loop RodBot simulation (examples/rodbot/*.yaml, $seeds seeds each; plots in results/)"
dirs=()
# run NAME SCENARIO [rodbot_sim options]: one row of the table ($run_seeds seeds if set)
run() {
  local name="$1" scenario="$2"
  shift 2
  "$sim/rodbot_sim" "$root/examples/rodbot/$scenario.yaml" -o "$out/$name" --seeds "${run_seeds:-$seeds}" "$@"
  dirs+=("$out/$name")
}
# the harsher plant (the default), then the simple plant and no disturbances (docs/simulation.md)
run loop loop
run loop_fast loop_fast
run obstacle obstacle
run obstacle_prediction obstacle --obstacles-at prediction
run obstacle_fast obstacle_fast
run obstacle_fast_prediction obstacle_fast --obstacles-at prediction
run loop_fast_rate loop_fast_rate
run obstacle_fast_rate obstacle_fast_rate
run obstacle_fast_rate_prediction obstacle_fast_rate --obstacles-at prediction
run obstacle_detour obstacle --detour on
run obstacle_fast_detour obstacle_fast --detour on
run obstacle_fast_rate_detour obstacle_fast_rate --detour on
# obstacles that move and appear, the detour replanned online (50 seeds each: their own table)
for m in moving_cross moving_walk moving_appear moving_gap; do
  for v in "$m" "${m}_fast"; do
    run_seeds="$moving_seeds" run "$v" "$v"
  done
done
if [ -f "$shared/calibration/mfg-100/coil0.txt" ]; then
  run loop_coils loop_coils
fi
run loop_simple loop --plant simple --no-plots
run loop_fast_simple loop_fast --plant simple --no-plots
run obstacle_simple obstacle --plant simple --no-plots
run obstacle_prediction_simple obstacle --plant simple --obstacles-at prediction --no-plots
run obstacle_fast_detour_simple obstacle_fast --plant simple --detour on --no-plots
for s in loop obstacle; do
  "$sim/rodbot_sim" "$root/examples/rodbot/$s.yaml" -o "$out/${s}_ideal" --plant ideal --no-plots
  dirs+=("$out/${s}_ideal")
done
"$sim/rodbot_sim" "$root/examples/rodbot/obstacle_fast.yaml" -o "$out/obstacle_fast_detour_ideal" --plant ideal --detour on --no-plots
dirs+=("$out/obstacle_fast_detour_ideal")
firmware="$root/build/release/rodbot_firmware_lockstep/rodbot_firmware_lockstep.elf"
if [ -f "$firmware" ]; then
  echo "=== The loop scenario with the coil driver firmware in the loop (QEMU -icount, lock-step, $seeds seeds)"
  "$sim/rodbot_sim" "$root/examples/rodbot/loop.yaml" -o "$out/loop_firmware" --firmware "$firmware" --seeds "$seeds"
  dirs+=("$out/loop_firmware")
  echo "=== The obstacle scenario on the planned detour with the firmware in the loop ($seeds seeds)"
  "$sim/rodbot_sim" "$root/examples/rodbot/obstacle.yaml" -o "$out/obstacle_detour_firmware" --detour on --firmware "$firmware" \
    --seeds "$seeds" --no-plots
  dirs+=("$out/obstacle_detour_firmware")
  echo "=== Obstacles crossing the path, the detour replanned online, with the firmware in the loop ($moving_seeds seeds)"
  "$sim/rodbot_sim" "$root/examples/rodbot/moving_cross.yaml" -o "$out/moving_cross_firmware" --firmware "$firmware" \
    --seeds "$moving_seeds" --no-plots
  dirs+=("$out/moving_cross_firmware")
fi
echo
"$sim/rodbot_report" "${dirs[@]}" | tee "$out/table.md"

if [ -x "$root/build/release/examples/coils/coil_capacity_report" ]; then
  echo
  echo "=== Coil systems: rotating field held over a turn, zero-gradient and field-only mode"
  "$root/build/release/examples/coils/coil_capacity_report" | tee "$out/coils_capacity.md"
fi

testset="$shared/qp-testset"
if [ -f "$testset/optima.tsv" ]; then
  echo
  echo "=== Reference solver on the Maros–Meszaros set"
  "$root/build/release/tests/reference/magmpc-reference" --optima "$testset/optima.tsv" "$testset"/*.QPS | tail -3
else
  echo "run: the Maros–Meszaros set is not at $testset (set MAGMPC_SHARED_DIR); skipped" >&2
fi

bin="$root/build/release/tests/crosscheck"
echo
echo "=== Generated RodBot solver (float32, N = 4) against the reference solver, host and Cortex-M4F (QEMU)"
# A failing instance is listed and reported, not hidden.
"$bin/rodbot_mpc_crosscheck" --cases 200 --seed 7 | tail -2 ||
  echo "run: the host cross-check reported failing instances"
"$bin/rodbot_mpc_crosscheck" --cases 200 --seed 7 --qemu "$root/build/release/target/rodbot_mpc_target.elf" | tail -2 ||
  echo "run: the target cross-check reported failing instances"
