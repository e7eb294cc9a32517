#!/usr/bin/env bash
# The M4F figures of BENCHMARKS.md: every benchmark solver's E or H sequence (warm and cold) under QEMU
# (-icount: instruction counts independent of the machine), with the host accuracy table of the same run.
# Usage: scripts/m4f-figures.sh [BUILD_DIR] > figures.txt   (about 15 minutes on 2 cores)
set -euo pipefail
b=${1:-build/release}
run() {  # solver, families...
  local s=$1; shift
  echo "== $s"
  "$b/tests/crosscheck/${s}_crosscheck" --cases 0 --seed 3 --families "$@" --qemu "$b/target/${s}_target.elf" 2>&1 |
    grep -vE "^(FAIL|allow-list)" || true
  local obj
  obj=$(find "$b/target/CMakeFiles/${s}_target.elf.dir" -name "${s}.c.obj" | head -1)
  echo "text $(arm-none-eabi-size -A "$obj" | awk '$1 ~ /^\.text/ {t += $2} END {print t}') B;" \
       "$(grep -E '^\.(data|bss)' "$b/target/${s}_target.size.txt" | awk '{printf "%s %s B; ", $1, $2}')" \
       "stack $(find "$b/target/CMakeFiles/${s}_target.elf.dir" -name "${s}.c.su" -exec sort -k2 -n -t$'\t' {} + | tail -1 | cut -f2) B (largest frame)"
}
for N in 4 10 20 50 100; do
  for r in r0 r1; do
    run bench_n${N}_${r}_f32 benchmark benchmark_cold
    run hard_n${N}_${r}_f32 hard hard_cold
  done
done
for N in 4 50; do
  run bench_admm_n${N}_r0_f32 benchmark benchmark_cold
  run hard_admm_n${N}_r0_f32 hard hard_cold
done
run rodbot_mpc benchmark benchmark_cold hard hard_cold paper random
