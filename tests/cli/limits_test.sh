#!/usr/bin/env bash
# The limits that keep hostile input from taking the host's memory or printing without end:
# each stops with a clear message naming the flag that raises it, and the flag raises it.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
in="$dir/inputs"

# Memory the sandbox allocates for writes (--max-memory MIB, default 256).
expect memory_limit_names_its_flag 3 'exit: memory_fault' \
  "two_mib.asm:4: error: memory fault: the write to 0x10100000 needs more than the sandbox's 1 \
MiB \(a runaway pointer\?\); raise it with --max-memory" -- \
  run "$in/two_mib.asm" --max-memory 1
expect memory_limit_raised_runs 0 'exit: returned' '' -- run "$in/two_mib.asm" --max-memory 2
expect memory_limit_applies_to_analyze 3 '' 'needs more than the sandbox.s 1 MiB' -- \
  analyze "$in/two_mib.asm" --iterations 400 --max-memory 1
expect memory_limit_is_in_the_parameters 0 '"max_memory_mib": 2' '' -- \
  analyze "$in/two_mib.asm" --max-memory 2 --json
expect memory_limit_has_a_range 2 '' '--max-memory: .*' -- run "$in/two_mib.asm" --max-memory 0

# Faces of an OBJ file (--max-faces N, default 100000), and 3 vertices per face.
printf 'v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n' > "$scratch/base.obj"
{ cat "$scratch/base.obj"; printf 'f 1/1 2/2 3/3\nf 1/1 3/3 4/4\nf 2/2 3/3 4/4\n'; } > "$scratch/three.obj"
expect face_limit_names_its_line_and_flag 2 '' \
  'three.obj:11: error: more than 2 faces \(a limit: raise it with --max-faces\)' -- \
  render --loop tmap_6tick --scene "$scratch/three.obj" --max-faces 2
expect face_limit_raised_renders 0 'tmap_6tick' '' -- \
  render --loop tmap_6tick --scene "$scratch/three.obj" --max-faces 3
{ cat "$scratch/base.obj"; printf 'f 1/1 2/2 3/3 4/4 1/1\n'; } > "$scratch/polygon.obj"
expect face_limit_counts_the_triangles_of_a_polygon 2 '' 'polygon.obj:9: error: more than 2 faces' -- \
  render --loop tmap_6tick --scene "$scratch/polygon.obj" --max-faces 2
{ cat "$scratch/base.obj"; printf 'v 0 0 0\nv 0 0 1\nv 0 1 1\nf 1/1 2/2 3/3\n'; } > "$scratch/seven.obj"
expect vertex_limit_follows_the_face_limit 2 '' \
  'seven.obj:[0-9]+: error: more than 6 vertices \(3 per face\) \(a limit: raise it with --max-faces\)' -- \
  render --loop tmap_6tick --scene "$scratch/seven.obj" --max-faces 2

# RUN and CHECK lines per file (--max-checks N, default 10000).
printf '; RUN: analyze\n; CHECK: parameters.mode == "block"\n; CHECK: parameters.iterations == 100\n%s\n' \
  "$(cat "$dir/add.asm")" > "$scratch/checked.asm"
lines=3
expect check_line_limit_names_its_flag 2 \
  "error: more than $((lines - 1)) RUN and CHECK lines in one file \(a limit: raise it with --max-checks\)" '' -- \
  check "$scratch/checked.asm" --max-checks $((lines - 1))
expect check_line_limit_raised_checks 0 'passed, 0 failed' '' -- \
  check "$scratch/checked.asm" --max-checks "$lines"

# Lines of `run --trace` (--trace-max-lines N, default 1000000).
expect trace_limit_warns 0 '' \
  'warning: the trace shows the first 3 instructions, not the [0-9]+ after them; raise the limit with --trace-max-lines' -- \
  run "$in/nested.asm" --trace --trace-max-lines 3
check trace_limit_prints_that_many_lines \
  bash -c "[ \$('$p5sim' run '$in/nested.asm' --trace --trace-max-lines 3 2>/dev/null | grep -cE '^[0-9a-f]{8}  ') -eq 3 ]"
check trace_limit_bounds_the_json_trace \
  bash -c "'$p5sim' run '$in/nested.asm' --trace --json --trace-max-lines 3 2>/dev/null |
    python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(len(d[\"trace\"]) != 3 or not d[\"warnings\"])'"
expect whole_trace_has_no_warning 0 '' '' -- run "$in/nested.asm" --trace
check whole_trace_has_no_warning_text bash -c "! '$p5sim' run '$in/nested.asm' --trace 2>&1 >/dev/null | grep -q warning"

finish
