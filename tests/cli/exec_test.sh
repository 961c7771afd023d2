#!/usr/bin/env bash
# `p5sim run`: execution outside the program, the stack, and the run's text and JSON output.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
in="$dir/inputs"

# Executing outside the program is a fetch fault in either memory mode (review C2, H3).
for mode in "" --strict-memory; do
  expect "wild_jump_is_a_fetch_fault${mode}" 3 'exit: fetch_fault' \
    'wildjmp.asm:2: error: jump to 0xdeadbeef, which holds no code \(from line 2: jmp eax\)' -- \
    run "$in/wildjmp.asm" $mode
  expect "wild_call_is_a_fetch_fault${mode}" 3 '' \
    'fuzz_run_badalloc.asm:1: error: call to 0x7bc3d77a, which holds no code' -- \
    run "$in/fuzz_run_badalloc.asm" $mode
  expect "running_off_the_end_says_so${mode}" 3 'instructions: 2' \
    'run_off_end.asm:3: error: execution ran past the end of the code at 0x00400008' -- \
    run "$in/run_off_end.asm" $mode
  expect "code_written_into_a_buffer_runs${mode}" 0 'eax=00000003' '' -- \
    run "$in/code_in_buffer.asm" $mode
  expect "self_modifying_code_runs${mode}" 0 'eax=0000000f' '' -- run "$in/smc.asm" $mode
done
# A wild jump stops at once: no runaway through zero memory.
bounded wild_jump_stops_within_a_second_in_1_GB \
  "ulimit -v 1000000; timeout 1 '$p5sim' run '$in/wildjmp.asm'; [ \$? -eq 3 ]"

# A runaway pointer ends at the sandbox's memory limit, not at the host's.
expect runaway_pointer_stops_at_the_sandbox_limit 3 'exit: memory_fault' \
  "runaway_pointer.asm:3: error: memory fault: the write to 0x20000000 needs more than the \
sandbox's 256 MiB" -- \
  run "$in/runaway_pointer.asm"

# A runaway through zeros the program wrote (code, as a page it wrote into) ends at the
# predecode cache's limit: memory stays bounded (about 300 MB) whatever the step count.
expect runaway_through_a_written_buffer_stops_at_the_decode_limit 3 'exit: decode_limit' \
  'error: p5sim holds 1048576 decoded instructions, its limit' -- \
  run "$in/runaway_in_buffer.asm"

# The stack (review C3): a stack fault in strict mode; a warning in the sandbox, then a
# fault when the stack reaches the program.
expect recursion_is_a_stack_fault_in_strict_mode 3 'exit: stack_fault' \
  'recurse.asm:2: error: stack overflow: access at 0x007efffc, below the 64 KiB stack' -- \
  run "$in/recurse.asm" --strict-memory
warning='warning: the stack left its 64 KiB region 0x007f0000-0x00800000: ESP = 0x007efffc'
expect recursion_in_the_sandbox_warns 3 '' "recurse.asm:2: $warning" -- run "$in/recurse.asm"
expect recursion_in_the_sandbox_stops_at_the_program 3 'exit: stack_fault' \
  'error: stack overflow: the stack grew down into the program at 0x00400ffc' -- \
  run "$in/recurse_strict.asm"
expect recursion_in_the_sandbox_stops_at_a_mem_file 3 '' \
  'error: stack overflow: the stack grew down into a --mem file at 0x007e0ffc' -- \
  run "$in/recurse.asm" --mem 0x7e0000="$dir/load.bin"
check recursion_in_the_sandbox_warns_only_once \
  bash -c "'$p5sim' run '$in/recurse_strict.asm' 2>&1 | grep -c warning: | grep -qx 1"
expect deep_stack_in_the_sandbox_is_a_warning 0 'exit: returned' \
  'deep_stack.asm:3: warning: the stack left its 64 KiB region' -- run "$in/deep_stack.asm"
expect deep_stack_warning_is_in_the_json 0 '"warnings": \[' '' -- \
  run "$in/deep_stack.asm" --json
expect deep_stack_warning_in_analyze 0 '' 'deep_stack.asm:3: warning: the stack left' -- \
  analyze "$in/deep_stack.asm" --iterations 20000
expect recursion_in_analyze_is_a_stack_fault 3 '' 'recurse.asm:2: error: stack overflow' -- \
  analyze "$in/recurse.asm"
expect deep_stack_is_a_stack_fault_in_strict_mode 3 '' 'stack overflow' -- \
  run "$in/deep_stack.asm" --strict-memory

# The 67h prefix (review U8).
expect addr16_without_memory_operand_runs 0 'eax=00000001' '' -- run "$in/addr16_no_memory.asm"
expect addr16_with_memory_operand_is_unsupported 2 '' \
  "16-bit addressing \(67h prefix\) is not modelled" -- run "$in/addr16_memory.asm"

# RDTSC and HLT (review U15, D6).
expect rdtsc_in_run_is_the_instruction_count 0 'eax=00000002' \
  'note: RDTSC returned the count of instructions executed before it' -- run "$in/rdtsc.asm"
expect hlt_is_not_counted 0 'instructions: 1' '' -- run "$in/hlt.asm"

# A fault's output (review U14): the registers are the state at the fault; the JSON
# carries the error object next to `exit`.
expect fault_text_labels_the_state 3 '^machine state at the fault:$' '' -- run "$in/wildjmp.asm"
expect fault_json_has_the_error_object 3 '"kind": "fetch_fault"' '' -- \
  run "$in/wildjmp.asm" --json
expect fault_json_keeps_exit 3 '"reason": "fetch_fault"' '' -- run "$in/wildjmp.asm" --json
expect clean_run_text_has_no_label 0 '^eax=' '' -- run "$dir/add.asm"

# --trace --json (review W13): the trace is in the JSON.
check trace_json_is_valid_json \
  bash -c "'$p5sim' run '$dir/add.asm' --trace --json | python3 -m json.tool >/dev/null"
check trace_json_has_one_object_per_step bash -c "'$p5sim' run '$dir/add.asm' --reg ebx=41 \
  --trace --json | python3 -c 'import json,sys; t=json.load(sys.stdin)[\"trace\"]; \
  assert len(t) == 3 and t[1][\"text\"] == \"add eax, 1\" and t[1][\"writes\"] == {\"eax\": 42} \
  and t[1][\"line\"] == 2 and t[1][\"bytes\"] == \"83 c0 01\" and t[1][\"address\"] == 0x400002 \
  and t[2][\"branch_target\"] == 0xfffffff0 and t[2][\"accesses\"][0][\"kind\"] == \"read\", t'"
check trace_json_of_a_fault_is_valid_json \
  bash -c "'$p5sim' run '$in/wildjmp.asm' --trace --json | python3 -m json.tool >/dev/null"

finish
