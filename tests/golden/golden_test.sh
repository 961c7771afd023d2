#!/usr/bin/env bash
# Golden files for the text views of `p5sim analyze`: each case's output must match its
# file byte for byte. P5SIM_UPDATE_GOLDEN=1 rewrites the files (review the diff).
set -u
p5sim="$1"
root="$2"        # the source tree: commands run there so paths in the output are relative
golden="$root/tests/golden"
cd "$root" || exit 2
passed=0
failed=0

check() {
  local name="$1"
  shift
  local out
  out=$("$p5sim" "$@" 2>&1)
  if [ "${P5SIM_UPDATE_GOLDEN:-0}" = 1 ]; then
    printf '%s\n' "$out" >"$golden/$name.txt"
  fi
  if diff -u "$golden/$name.txt" <(printf '%s\n' "$out") >/dev/null; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $name: output differs from tests/golden/$name.txt"
    diff -u "$golden/$name.txt" <(printf '%s\n' "$out") | head -40
  fi
}

# The pipeline's views with all data in L1 (the loops' derived figures), then the memory
# view with the p54c-120 memory system.
check analyze_4tick_summary_info analyze asm/tmap_4tick_rtl.asm --iterations 50 --perfect-dcache
check analyze_6tick_pairs analyze asm/tmap_6tick.asm --iterations 50 --pairs --perfect-dcache
check analyze_lookup_dword_pairs analyze asm/tmap_lookup_dword.asm --iterations 20 --pairs --perfect-dcache
check analyze_palmer_timeline analyze asm/tmap_palmer_rtl.asm --iterations 8 --timeline \
  --timeline-max-iterations 3 --perfect-dcache
check analyze_carry_bottlenecks analyze asm/tmap_carry.asm --iterations 40 --bottlenecks --perfect-dcache
check analyze_ticks_only analyze asm/tmap_5tick.asm --ticks-only --perfect-dcache
check analyze_6tick_memory analyze asm/tmap_6tick.asm --iterations 50 --memory

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
