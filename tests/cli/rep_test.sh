#!/usr/bin/env bash
# REP string instructions end to end: run and analyze count them alike (one instruction
# per iteration), every iteration's accesses reach the memory system, and a REP that
# writes over its own code runs to the end.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
rep="$dir/../report/rep"

# repstos5.asm: cld, three movs, five rep stosd iterations, a load and ret.
expect run_counts_each_rep_iteration 0 '"instructions": 11,' '' -- run "$rep/repstos5.asm" --json
expect analyze_counts_each_rep_iteration 0 '"instructions": 11,' '' -- \
  analyze "$rep/repstos5.asm" --iterations 1 --json
expect analyze_summary_counts_each_rep_iteration 0 'Instructions: .* 11 in the whole run' '' -- \
  analyze "$rep/repstos5.asm" --iterations 1
# The memory view's row of rep stosd: five accesses, five L1 misses (no write-allocate).
expect every_rep_iteration_reaches_the_memory_system 0 \
  '^ +4 +5 +5 +0\.0 .*rep stosd' '' -- analyze "$rep/repstos5.asm" --iterations 1 --memory
expect l1_counts_every_rep_write 0 '5 writes, 5 missed' '' -- \
  analyze "$rep/repstos5.asm" --iterations 1 --memory

# A 4 KiB rep movsd memcpy to memory not in L1 is bound by the write buffers (P5-TIMING
# 9.4); with every access an L1 hit it takes 12+n (11).
with_memory=$("$p5sim" analyze "$rep/repmovs.asm" --iterations 2 --warmup 1 --ticks-only)
all_in_l1=$("$p5sim" analyze "$rep/repmovs.asm" --iterations 2 --warmup 1 --ticks-only --perfect-dcache)
check rep_movsd_costs_more_with_the_memory_system \
  awk -v m="$with_memory" -v p="$all_in_l1" 'BEGIN { exit !(m > 2 * p) }'
expect rep_movsd_all_in_l1_follows_the_rep_rule 0 '^1046\.00$' '' -- \
  analyze "$rep/repmovs.asm" --iterations 2 --warmup 1 --ticks-only --perfect-dcache

# The review's overwrite_code.asm: rep stosb of 64 NOPs from start, over its own bytes;
# all 64 iterations run (W16), then the NOPs it wrote.
trace_reps() { "$p5sim" run "$dir/inputs/overwrite_code.asm" --trace --max-steps 100 2>/dev/null | grep -c 'rep stosb'; }
check rep_over_its_own_code_runs_every_iteration test "$(trace_reps)" -eq 64
expect rep_over_its_own_code_then_runs_what_it_wrote 3 '^0040001[0-9a-f]  90 +nop' 'step limit of 100' -- \
  run "$dir/inputs/overwrite_code.asm" --trace --max-steps 100
expect rep_over_its_own_code_finishes 0 'ecx=00000000' '' -- run "$rep/rep_self_overwrite.asm"
expect rep_over_its_own_code_counts_alike 0 '"instructions": 19,' '' -- \
  analyze "$rep/rep_self_overwrite.asm" --iterations 1 --json

finish
