#!/usr/bin/env bash
# End-to-end checks of the p5sim command line: results, error messages and exit codes
# (0 success, 1 a check failed or pixels differ, 2 usage or input error, 3 simulation
# aborted).
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
# A loop with a deliberate error, which the pixel check must catch: u drifts by 1/256.
cp "$asm/span_contract.inc" "$scratch/"
sed 's/^\(        add     ecx, esi .*\)$/\1\n        inc     ecx/' "$asm/tmap_6tick.asm" >"$scratch/tmap_6tick_broken.asm"
grep -q 'inc     ecx' "$scratch/tmap_6tick_broken.asm" || { echo "FAIL: could not derive the broken loop"; exit 1; }

expect reg_sets_initial_value 0 '"eax": 42' '' -- run "$dir/add.asm" --reg ebx=41 --json
expect json_has_exit_reason 0 '"reason": "returned"' '' -- run "$dir/add.asm" --json
expect json_counts_instructions 0 '"instructions": 3' '' -- run "$dir/add.asm" --json
expect text_output 0 'eax=00000010' '' -- run "$dir/add.asm" --reg EBX=0xf
expect entry_label 0 'eax=00000007' '' -- run "$dir/add.asm" --entry other
expect unknown_entry 2 '' "no label 'nowhere'" -- run "$dir/add.asm" --entry nowhere
expect trace_lines 0 '00400000  89 d8 +mov eax, ebx +eax=00000029' '' -- \
  run "$dir/add.asm" --reg ebx=41 --trace
expect mem_file_loaded 0 '"eax": 1145258561' '' -- run "$dir/load.asm" --mem 0x100000="$dir/load.bin" --json
expect nasm_error_has_file_and_line 2 '' 'nasm_error.asm:3: error:' -- run "$dir/nasm_error.asm"
expect unsupported_names_everything 2 '' \
  "unsupported.asm:2: error: unsupported instruction 'cmove eax, ebx'" -- run "$dir/unsupported.asm"
expect unsupported_shows_bytes 2 '' '0x00400005: cmove eax, ebx  \(0f 44 c3\)' -- run "$dir/unsupported.asm"
expect unsupported_shows_source 2 '' 'source: cmove   eax, ebx' -- run "$dir/unsupported.asm"
expect step_limit 3 '"reason": "step_limit"' 'runaway.asm:[12]: error: step limit of 1000' -- \
  run "$dir/runaway.asm" --max-steps 1000 --json
expect divide_error 3 '' 'divide.asm:3: error: divide error' -- run "$dir/divide.asm"
expect sandbox_reads_zero 0 'eax=00000000' '' -- run "$dir/fault.asm"
expect strict_memory_faults 3 '' 'fault.asm:2: error: memory fault: access to unmapped address 0x12340000' -- \
  run "$dir/fault.asm" --strict-memory
expect missing_file 2 '' 'no such file' -- run "$dir/does_not_exist.asm"
expect bad_flag 2 '' '' -- run "$dir/add.asm" --no-such-flag
expect bad_reg_value 2 '' "--reg eax=zz: 'zz' is not a whole number" -- run "$dir/add.asm" --reg eax=zz
expect bad_reg_name 2 '' "unknown register 'xyz'" -- run "$dir/add.asm" --reg xyz=1

# analyze
expect analyze_loop_mode 0 '\(loop mode\)' '' -- analyze "$dir/agi.asm"
expect analyze_block_mode 0 '\(block mode\)' '' -- analyze "$dir/block.asm" --iterations 10
expect analyze_ticks_only 0 '^4\.00$' '' -- analyze "$dir/agi.asm" --ticks-only --perfect-dcache
expect analyze_no_agi_is_faster 0 '^3\.00$' '' -- analyze "$dir/agi.asm" --ticks-only --no-agi --perfect-dcache
expect analyze_names_the_agi 0 'agi: esi written in the previous clock' '' -- analyze "$dir/agi.asm" --pairs
expect analyze_json_schema 0 '"schema": 1' '' -- analyze "$dir/agi.asm" --json --perfect-dcache
expect analyze_json_summary 0 '"ticks_per_iteration": 4\.0' '' -- analyze "$dir/agi.asm" --json --perfect-dcache
expect analyze_json_stalls 0 '"agi": 1\.0' '' -- analyze "$dir/agi.asm" --json
expect analyze_json_timeline 0 '"why_not_paired": "' '' -- analyze "$dir/agi.asm" --json --timeline
expect analyze_bottlenecks 0 'agi +1\.00' '' -- analyze "$dir/agi.asm" --bottlenecks
expect analyze_iterations_counted 0 'Iterations: +40 \(warm-up 10, steady 30\)' '' -- \
  analyze "$dir/agi.asm" --iterations 40
expect analyze_bad_iterations 2 '' '' -- analyze "$dir/agi.asm" --iterations 0
expect analyze_bad_cpu 2 '' '' -- analyze "$dir/agi.asm" --cpu k6
expect analyze_nasm_error 2 '' 'nasm_error.asm:3: error:' -- analyze "$dir/nasm_error.asm"
expect analyze_unsupported 2 '' "unsupported instruction 'cmove eax, ebx'" -- analyze "$dir/unsupported.asm"
expect analyze_divide_error 3 '' 'divide error' -- analyze "$dir/divide.asm"

# render
expect render_matches_reference 0 'mismatching pixels 0' '' -- render --loop "$asm/tmap_6tick.asm" --scene mesh
expect render_ticks_per_pixel 0 'fitted: 6\.[0-9]+ per pixel' '' -- render --loop "$asm/tmap_6tick.asm" --scene quad0 --perfect-dcache
expect render_json 0 '"mismatched_pixels": 0' '' -- render --loop "$asm/tmap_6tick.asm" --scene cube --json
expect render_catches_a_broken_loop 1 'mismatching pixels [1-9]' 'pixels differ from the reference' -- \
  render --loop "$scratch/tmap_6tick_broken.asm" --scene quad0
expect render_lookup_loop_matches 0 'mismatching pixels 0' '' -- render --loop "$asm/tmap_lookup.asm" --scene random
expect render_lookup_counts_triangle_setup 0 'per-triangle setup: [0-9]+ clocks over 6 triangles' '' -- \
  render --loop "$asm/tmap_lookup.asm" --scene cube
expect render_bad_reference 2 '' "unknown reference span 'exact'" -- render --loop "$dir/bad_reference.asm"
expect render_needs_span_label 2 '' "no label 'span'" -- render --loop "$dir/add.asm"
expect render_unknown_scene 2 '' "no scene 'teapot'" -- render --loop "$asm/tmap_6tick.asm" --scene teapot
expect render_bad_texture 2 '' 'cannot read the file' -- render --loop "$asm/tmap_6tick.asm" --texture nowhere.png
expect render_bad_obj 2 '' 'bad.obj:2: error: .v. needs three numbers' -- render --loop "$asm/tmap_6tick.asm" --scene "$dir/bad.obj"

expect render_table 0 'tmap_lookup +0 +[0-9.]+' '' -- render --scene cube --loop "$asm/tmap_6tick.asm" --loop "$asm/tmap_lookup.asm"
expect render_table_fails_on_a_broken_loop 1 'tmap_6tick_broken +[1-9]' '' -- \
  render --scene quad0 --loop "$asm/tmap_6tick.asm" --loop "$scratch/tmap_6tick_broken.asm"

# Section 20: the tiled texture layout and the alternating direction.
expect render_tiled_loop_matches 0 'mismatching pixels 0' '' -- render --loop "$asm/tmap_tiled.asm" --scene quad90
expect render_alternating_tiled_loop_matches 0 'mismatching pixels 0' '' -- \
  render --loop "$asm/tmap_tiled_alt.asm" --scene quad0
# A row-by-row loop that claims the tiled reference finds the texture in tiles: wrong texels.
sed 's/^; REFERENCE: 16\.16$/; REFERENCE: tiled/' "$asm/tmap_16_16.asm" >"$scratch/tmap_16_16_as_tiled.asm"
grep -q '^; REFERENCE: tiled$' "$scratch/tmap_16_16_as_tiled.asm" || { echo "FAIL: could not derive the 16:16 loop"; exit 1; }
expect render_tiled_reference_stores_the_texture_in_tiles 1 'mismatching pixels [1-9]' '' -- \
  render --loop "$scratch/tmap_16_16_as_tiled.asm" --scene quad0

# Traces of one span routine on a scanline that starts and ends inside a dword and a
# line: 100 pixels from frame offset 5 on row ROW ($2). The variables go in as a file.
span_vars() {
  local row="$1" v
  for v in 0x600005 100 0x00100000 0x00208000 0xC000 0x4000 0xC0 0x40 0x500000 0x700000 321 "$row"; do
    printf "$(printf '\\x%02x\\x%02x\\x%02x\\x%02x' $((v & 255)) $((v >> 8 & 255)) $((v >> 16 & 255)) $((v >> 24 & 255)))"
  done >"$scratch/vars.bin"
}
# The frame accesses of FILE's span routine, one "r|w ADDRESS SIZE" a line.
frame_accesses() {
  "$p5sim" run "$1" --entry span --mem 0x4e0000="$scratch/vars.bin" --trace |
    grep -oE '\[[rw] 0060[0-9a-f]{4}:[0-9]' | tr '[:' '  '
}

# Section 19: no pixel is written into a 32-byte line that the loop has not read first.
reads_each_line_before_writing_it() {
  local kind addr size seen=" " writes=0
  while read -r kind addr size; do
    local line=$((16#$addr >> 5))
    if [ "$kind" = r ]; then
      seen+="$line "
    elif [[ "$seen" != *" $line "* ]]; then
      echo "0x$addr written before its line was read"
      return 1
    else
      writes=$((writes + 1))
    fi
  done < <(frame_accesses "$1")
  [ "$writes" -eq 100 ] || { echo "$writes pixels written, not 100"; return 1; }
}
span_vars 0
check cache_warm_reads_each_line_before_writing_it reads_each_line_before_writing_it "$asm/tmap_cache_warm.asm"
grep -v '; read the line into the cache' "$asm/tmap_cache_warm.asm" >"$scratch/tmap_cache_cold.asm"
check cache_warm_check_catches_a_loop_without_the_read \
  fails reads_each_line_before_writing_it "$scratch/tmap_cache_cold.asm"

# Section 19: aligned dwords between 3 head pixels (offsets 5-7) and 1 tail pixel (104).
writes_aligned_dwords() {
  local kind addr size bytes=0 dwords=0
  while read -r kind addr size; do
    [ "$kind" = w ] || continue
    if [ "$size" = 4 ]; then
      [ $((16#$addr % 4)) -eq 0 ] || { echo "dword at 0x$addr is not aligned"; return 1; }
      dwords=$((dwords + 1))
    else
      bytes=$((bytes + 1))
    fi
  done < <(frame_accesses "$1")
  [ "$bytes" -eq 4 ] && [ "$dwords" -eq 24 ] || { echo "$bytes bytes and $dwords dwords, not 4 and 24"; return 1; }
}
check dword_write_writes_aligned_dwords writes_aligned_dwords "$asm/tmap_dword_write.asm"

# Section 20: even rows left to right, odd rows right to left.
first_write_at() {
  local got
  got=$(frame_accesses "$1" | awk '$1 == "w" { print $2; exit }')
  [ "$got" = "$2" ] || { echo "first pixel written at 0x$got, not 0x$2"; return 1; }
}
span_vars 0
check tiled_alt_draws_even_rows_left_to_right first_write_at "$asm/tmap_tiled_alt.asm" 00600005
span_vars 1
check tiled_alt_draws_odd_rows_right_to_left first_write_at "$asm/tmap_tiled_alt.asm" 00600068

# p5sim check: expectations in the asm, exit codes 0, 1, 2, 3 and --update.
cat >"$scratch/checked.asm" <<'ASM'
; RUN: analyze --iterations 20 --perfect-dcache
; CHECK: summary.ticks_per_iteration == 5 +- 0
; CHECK: summary.stalls.agi >= 2
start:  mov ecx, 10
.l:     mov ebx, esi
        mov eax, [ebx]
        dec ecx
        jnz .l
        ret
ASM
expect check_reports_file_line_expected_and_got 1 \
  'checked.asm:2: error: summary.ticks_per_iteration: expected 5 \+- 0, got 4$' '' -- check "$scratch/checked.asm"
expect check_notes_the_main_stalls_and_their_expectation 1 \
  'checked.asm:2: note: main stalls per iteration: agi 1\.00 \(expected >= 2, line 3\)' '' -- check "$scratch/checked.asm"
expect check_counts_passed_and_failed 1 '^0 passed, 2 failed$' '' -- check "$scratch/checked.asm"
cp "$scratch/checked.asm" "$scratch/updated.asm"
expect check_update_rewrites_failing_values 0 'updated.asm:3: updated: 2 -> 1' '' -- check --update "$scratch/updated.asm"
expect check_after_update_passes 0 '^2 passed, 0 failed$' '' -- check "$scratch/updated.asm"
diff <(sed -n 4,9p "$scratch/checked.asm") <(sed -n 4,9p "$scratch/updated.asm") >/dev/null &&
  grep -qx '; CHECK: summary.ticks_per_iteration == 4 +- 0' "$scratch/updated.asm" &&
  grep -qx '; CHECK: summary.stalls.agi >= 1' "$scratch/updated.asm" &&
  { passed=$((passed + 1)); } || { echo "FAIL check_update_keeps_the_rest_of_the_file"; failed=$((failed + 1)); }
printf '; RUN: analyze\n; CHECK: summary.cycles =~ 4\nstart: ret\n' >"$scratch/broken_check.asm"
expect check_broken_line_is_an_input_error 2 "broken_check.asm:2: error: unknown operator '=~'" '' -- check "$scratch/broken_check.asm"
printf '; RUN: analyze --strict-memory\n; CHECK: summary.cycles >= 0\nstart: mov eax, [0x12345678]\n ret\n' >"$scratch/faults.asm"
expect check_aborted_run_exits_3 3 'faults.asm:3: error: memory fault' '' -- check "$scratch/faults.asm"
expect check_without_run_lines 2 'no .; RUN:. lines' '' -- check "$dir/add.asm"
# A loop made slower on purpose (a 10-clock multiply where al is dead) draws the same
# pixels; its check names the file and line of the cycle figure.
sed 's/^\(        mov     \[edi\], al .*\)$/\1\n        imul    eax, eax/' "$asm/tmap_6tick.asm" >"$scratch/tmap_6tick_slow.asm"
expect check_catches_a_slower_loop 1 'tmap_6tick_slow.asm:[0-9]+: error: summary.ticks_per_iteration: expected 6 \+- 0, got 1[0-9]' '' -- \
  check "$scratch/tmap_6tick_slow.asm"
expect check_catches_a_broken_loops_pixels 1 'tmap_6tick_broken.asm:[0-9]+: error: workload.mismatched_pixels: expected 0 \+- 0, got [1-9]' '' -- \
  check "$scratch/tmap_6tick_broken.asm"

# The memory view and the memory object of the JSON report.
expect analyze_memory_view 0 'L1 data: +[0-9]+ reads, [0-9]+ missed' '' -- analyze "$asm/tmap_6tick.asm" --memory
expect analyze_json_memory 0 '"l1d_read_misses": [1-9]' '' -- analyze "$asm/tmap_6tick.asm" --json
expect analyze_perfect_dcache_has_no_misses 0 '"l1d_read_misses": 0' '' -- analyze "$asm/tmap_6tick.asm" --json --perfect-dcache

expect render_memory_heatmap 0 'memory heatmap .*: blue = [0-9]+ up to yellow = [1-9][0-9]* memory stall clocks' '' -- \
  render --loop "$asm/tmap_6tick.asm" --scene quad90 --memory-heatmap "$scratch/memory.png"
[ -s "$scratch/memory.png" ] && passed=$((passed + 1)) || { echo "FAIL render_memory_heatmap_written"; failed=$((failed + 1)); }

expect list_names_everything 0 'quad90 +full-screen quad' '' -- list
expect list_names_loops 0 'tmap_6tick' '' -- list

finish
