#!/usr/bin/env bash
# End-to-end checks of `p5sim check`: the inputs it accepts, the warnings and errors it
# gives (file:line, exit code 2 for a broken RUN or CHECK line), and what --update writes.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
inputs="$dir/inputs"
# A check that holds whatever the timing model predicts: the iterations asked for.
printf '; RUN: analyze --iterations 3\n; CHECK: parameters.iterations == 3\nstart: add eax, 1\n ret\n' >"$scratch/plain.asm"

# The review's CRLF file: every line is read (its last check may fail on the default
# machine, but no line is malformed and no message holds a raw CR).
crlf_is_read() {
  "$p5sim" check "$inputs/crlf.asm" >"$out" 2>&1
  local rc=$?
  cat "$out"
  [ "$rc" -le 1 ] && ! grep -q $'\r' "$out" && ! grep -q 'crlf.asm:[2-5]:' "$out" && grep -q '^[23] passed' "$out"
}
check check_reads_the_reviews_crlf_file crlf_is_read
printf '; RUN: analyze --perfect-dcache --perfect-icache\r\n; CHECK: summary.stalls.agi == 0 +- 0.01\r\n; CHECK: parameters.mode == block\r\nstart: add eax, 1\r\n ret\r\n' \
  >"$scratch/crlf_block.asm"
expect check_accepts_crlf_line_ends 0 '^2 passed, 0 failed$' '' -- check "$scratch/crlf_block.asm"
expect check_accepts_a_utf8_bom 0 '^1 passed, 0 failed$' '' -- check "$inputs/bom.asm"
printf '; RUN: analyze\n; CHECK: summary.cycles == 4 +- 0.01\033[31m\nstart: ret\n' >"$scratch/escape.asm"
expect check_messages_escape_control_characters 2 "escape.asm:2: error: tolerance '0\.01\\\\x1b\[31m' is not a number" '' -- \
  check "$scratch/escape.asm"
no_raw_escape() { "$p5sim" check "$scratch/escape.asm" | fails grep -q $'\033'; }
check check_messages_hold_no_raw_control_characters no_raw_escape

# RUN lines whose run prints no JSON report.
expect check_ticks_only_run_line_says_why 2 \
  'ticksonly.asm:1: error: --ticks-only in a RUN line: the run would print a bare number, not the JSON report' '' -- \
  check "$inputs/ticksonly.asm"
printf '; RUN: analyze --help\n; CHECK: summary.cycles >= 0\nstart: ret\n' >"$scratch/help.asm"
expect check_run_without_json_says_so 2 'help.asm:1: error: p5sim analyze printed no JSON report \(exit code 0\)' '' -- \
  check "$scratch/help.asm"
printf '; RUN: analyze --no-such-flag\n; CHECK: summary.cycles >= 0\nstart: ret\n' >"$scratch/badflag.asm"
expect check_run_with_a_bad_flag_names_it 2 'badflag.asm:1: (error|note): .*--no-such-flag' '' -- check "$scratch/badflag.asm"

# The run's own error, at its own file and line.
printf '; RUN: analyze --strict-memory\n; CHECK: summary.cycles >= 0\nstart: mov eax, [0x12345678]\n ret\n' >"$scratch/faults.asm"
expect check_reports_the_runs_error_at_its_line 3 'faults.asm:3: error: memory fault' '' -- check "$scratch/faults.asm"
expect check_names_the_run_line_of_the_runs_error 3 'faults.asm:1: note: in the run of this RUN line \(p5sim analyze exited with code 3\)' '' -- \
  check "$scratch/faults.asm"
printf '; RUN: analyze\n; CHECK: summary.cycles >= 0\nstart: foo eax\n ret\n' >"$scratch/nasm_error.asm"
expect check_reports_a_nasm_error_with_its_line 2 'nasm_error.asm:3: error: .*instruction expected' '' -- \
  check "$scratch/nasm_error.asm"
printf '; RUN: render --scene nosuch\n; CHECK: workload.mismatched_pixels == 0\nspan: ret\n' >"$scratch/noscene.asm"
expect check_reports_a_render_error 2 "noscene.asm:1: .*no scene 'nosuch'" '' -- check "$scratch/noscene.asm"

# Lines that look like checks but are not read.
expect check_warns_about_misspelt_lines 1 "typo.asm:4: warning: '; CHEKC:' is not read as a CHECK line" '' -- \
  check "$inputs/typo.asm"
expect check_warns_about_lower_case_lines 1 "typo.asm:5: warning: '; check:' is not read as a CHECK line" '' -- \
  check "$inputs/typo.asm"
expect check_reads_a_check_without_the_blank 1 'typo.asm:3: error: summary.ticks_per_iteration: expected 999' '' -- \
  check "$inputs/typo.asm"
expect check_counts_the_warnings 1 '^[0-9]+ passed, [0-9]+ failed, 2 warnings$' '' -- check "$inputs/typo.asm"
expect check_strict_fails_on_warnings 2 '2 warnings$' '' -- check --strict "$inputs/typo.asm"
expect check_strict_passes_without_warnings 0 '^1 passed, 0 failed$' '' -- check --strict "$scratch/plain.asm"
printf '; RUN: analyze\n; CHECK: summary.cycles >= 0\n; CHECK summary.cycles == 1\n; RUN analyze\nstart: ret ; CHECK: summary.cycles == 1\n' \
  >"$scratch/nocolon.asm"
expect check_warns_about_a_check_without_colon 0 "nocolon.asm:3: warning: '; CHECK' is not read as a CHECK line" '' -- \
  check "$scratch/nocolon.asm"
expect check_warns_about_a_run_without_colon 0 "nocolon.asm:4: warning: '; RUN' is not read as a RUN line" '' -- \
  check "$scratch/nocolon.asm"
expect check_warns_about_a_check_after_an_instruction 0 'nocolon.asm:5: warning: a RUN or CHECK comment after an instruction' '' -- \
  check "$scratch/nocolon.asm"

# Nothing to check is an error, not "0 passed".
mkdir -p "$scratch/empty" "$scratch/unchecked"
expect check_empty_directory_is_an_error 2 'empty: error: no \*\.asm files in this directory' '' -- check "$scratch/empty"
cp "$dir/add.asm" "$scratch/unchecked/"
expect check_directory_without_checks_is_an_error 2 "unchecked/add.asm: error: no '; RUN:' lines" '' -- check "$scratch/unchecked"
expect check_missing_file_is_an_error 2 'nosuch.asm: error: cannot read the file: No such file' '' -- check "$scratch/nosuch.asm"

# Operators and values.
cat >"$scratch/operators.asm" <<'ASM'
; RUN: analyze --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration > 0
; CHECK: summary.ticks_per_iteration < 1000
; CHECK: summary.ticks_per_iteration != 0
; CHECK: instructions.2.asm == "dec ecx"
; CHECK: instructions.2.asm != "inc ecx"
; CHECK: parameters.mode == loop
start:  mov ecx, 10
.l:     add eax, 1
        dec ecx
        jnz .l
        ret
ASM
expect check_operators_and_quoted_strings 0 '^6 passed, 0 failed$' '' -- check "$scratch/operators.asm"
printf '; RUN: analyze\n; CHECK: instructions.0.asm == "mov ecx, 1"\nstart: ret\n' >"$scratch/string_fails.asm"
expect check_quoted_string_failure_quotes_both 1 'string_fails.asm:2: error: instructions.0.asm: expected "mov ecx, 1", got ret' '' -- \
  check "$scratch/string_fails.asm"
printf '; RUN: analyze\n; CHECK: summary.tick_per_iteration == 1\n; CHECK: summary == 1\nstart: ret\n' >"$scratch/keys.asm"
expect check_unknown_key_lists_the_keys 2 "keys.asm:2: note: 'summary' has .*ticks_per_iteration" '' -- check "$scratch/keys.asm"
expect check_object_is_not_a_value 2 'keys.asm:3: error: summary: the report has an object here, not a value' '' -- \
  check "$scratch/keys.asm"
mkdir -p "$scratch/twice"
cp "$scratch/plain.asm" "$scratch/twice/"
expect check_file_named_twice_is_checked_once 0 '^1 passed, 0 failed$' '' -- \
  check "$scratch/twice" "$scratch/twice/plain.asm" "$scratch/twice/../twice/plain.asm"
mkdir -p "$scratch/pct"
cp "$scratch/plain.asm" "$scratch/pct/a%sb.asm"
expect check_file_name_with_percent_s 0 '^1 passed, 0 failed$' '' -- check "$scratch/pct/a%sb.asm"

# --update: the written precision, a count of its own, the rest of the file untouched (on
# the iterations asked for, which no timing change moves).
cat >"$scratch/precision.asm" <<'ASM'
; RUN: analyze --iterations 3
; CHECK: parameters.iterations == 7.5 +- 0.001
; CHECK: parameters.iterations == 3
; CHECK: parameters.iterations == 9 +- 0
; CHECK: parameters.iterations <= 1.0
start: add eax,1
 ret
ASM
expect check_update_keeps_the_written_decimals 0 'precision.asm:2: updated: 7\.5 -> 3\.0$' '' -- \
  check --update "$scratch/precision.asm"
cp "$scratch/precision.asm" "$scratch/precision_after.asm"
precisions_written() { grep -qx '; CHECK: parameters.iterations == 3.0 +- 0.001' "$1" &&
  grep -qx '; CHECK: parameters.iterations == 3 +- 0' "$1" &&
  grep -qx '; CHECK: parameters.iterations <= 3.0' "$1" && grep -qx ' ret' "$1"; }
check check_update_writes_each_line_at_its_precision precisions_written "$scratch/precision_after.asm"
sed -i 's/== 3\.0 +- 0\.001/== 7.5 +- 0.001/; s/<= 3\.0$/<= 1.0/' "$scratch/precision.asm"
expect check_update_counts_updated_apart 0 '^2 passed, 0 failed, 2 updated$' '' -- check --update "$scratch/precision.asm"
expect check_after_update_passes_everything 0 '^4 passed, 0 failed$' '' -- check "$scratch/precision.asm"
printf '; RUN: analyze --iterations 3\r\n; CHECK: parameters.iterations == 8\r\nstart: add eax,1\r\n ret\r\n' \
  >"$scratch/crlf_update.asm"
chmod 640 "$scratch/crlf_update.asm"
"$p5sim" check --update "$scratch/crlf_update.asm" >/dev/null
crlf_kept() { [ "$(grep -c $'\r$' "$1")" = 4 ] && grep -q $'== 3\r$' "$1" && [ "$(stat -c %a "$1")" = 640 ]; }
check check_update_keeps_crlf_and_the_file_mode crlf_kept "$scratch/crlf_update.asm"
printf '; RUN: analyze\n; CHECK: parameters.mode != block\nstart: ret\n' >"$scratch/not_equal.asm"
expect check_update_leaves_a_failing_not_equal 1 'not_equal.asm:2: note: --update has no value to write' '' -- \
  check --update "$scratch/not_equal.asm"

# What a passing run says besides its report reaches the user.
printf '; RUN: analyze\n; CHECK: summary.cycles >= 0\nstart: mov ecx, 10\n.l: add eax, 1\n dec ecx\n jnz .l\n ret\n' \
  >"$scratch/short.asm"
expect check_relays_the_runs_notes 0 'short.asm:1: note: .*iterations' '' -- \
  check "$scratch/short.asm"

# For CI: one JSON document, and the RUN lines that take long.
expect check_json_lists_each_check 1 '"status": "failed"' '' -- check --json "$inputs/typo.asm"
expect check_json_counts 1 '"warnings": 2' '' -- check --json "$inputs/typo.asm"
expect check_json_messages_have_severity 1 '"severity": "warning"' '' -- check --json "$inputs/typo.asm"
expect check_json_for_an_empty_directory 2 '"exit_code": 2' '' -- check --json "$scratch/empty"
expect check_slow_notes_long_run_lines 0 'plain.asm:1: note: the RUN line took [0-9.]+ s \(--slow 1e-06\)' '' -- \
  check --slow 0.000001 "$scratch/plain.asm"
printf '; RUN: analyze --iterations 100000000 --max-steps 100000000000\n; CHECK: summary.cycles >= 0\nstart: mov ecx, 100000000\n.l: add eax, 1\n dec ecx\n jnz .l\n ret\n' \
  >"$scratch/long.asm"
expect check_timeout_stops_a_long_run 3 'long.asm:1: error: p5sim analyze was stopped after --timeout 0.5 s' '' -- \
  check --timeout 0.5 "$scratch/long.asm"
expect check_slow_needs_a_positive_number 2 '' 'slow' -- check --slow 0 "$scratch/plain.asm"

finish
