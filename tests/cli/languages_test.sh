#!/usr/bin/env bash
# Sources other than NASM, end to end: a C file compiled by GCC, a GNU as file and its NASM
# twin give the same figures; CHECK lines in each language's comments; views at the C or
# GNU as line; the tools' errors at their file and line (exit 2).
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
in="$dir/inputs/languages"
examples="$dir/../../docs/examples"

expect CFunctionIsTimed 0 '^3\.00$' '' -- analyze "$examples/sum.c" --perfect-dcache --ticks-only
expect GnuAsFileIsTimed 0 '^3\.00$' '' -- analyze "$examples/loop.s" --perfect-dcache --ticks-only
expect NasmTwinIsTimedAlike 0 '^3\.00$' '' -- analyze "$in/loop.asm" --perfect-dcache --ticks-only
expect ViewsShowTheCLine 0 '^ +[0-9]+ +11  [0-9a-f]{8} .*add edx, dword ptr \[eax\]' '' -- \
  analyze "$examples/sum.c" --perfect-dcache
expect ViewsShowTheGnuAsLine 0 '^ +[0-9]+ +8  [0-9a-f]{8} .*mov al, byte ptr \[ebx\]' '' -- \
  analyze "$examples/loop.s" --perfect-dcache
expect CChecksUseSlashes 0 '2 passed, 0 failed' '' -- check "$examples/sum.c"
expect GnuAsChecksUseHashes 0 '1 passed, 0 failed' '' -- check "$examples/loop.s"
expect CflagsReachGcc 2 '' 'unrecognized command-line option .-fno-such-flag.' -- \
  run "$examples/sum.c" --cflags "-m32 -fno-such-flag"
printf 'int start(void) { return ANSWER; }\n' >"$scratch/answer.c"
expect ADefineReachesGcc 0 'eax=0000002a' '' -- run "$scratch/answer.c" -D ANSWER=42 --entry start

printf 'int f(void) {\n  return 1\n}\n' >"$scratch/bad.c"
expect CErrorIsAtItsLine 2 '' 'bad\.c:2: error: expected' -- run "$scratch/bad.c"
printf 'start:\n  movl %%eax, %%ebx\n  frobnicate %%eax\n' >"$scratch/bad.s"
expect GnuAsErrorIsAtItsLine 2 '' 'bad\.s:3: error: .*frobnicate' -- run "$scratch/bad.s"
printf 'int missing(void);\nvoid start(void) { missing(); }\n' >"$scratch/undefined.c"
expect UndefinedSymbolIsNamed 2 '' "undefined reference to .missing'" -- run "$scratch/undefined.c"
printf 'start:\n  .code16\n  ret\n' >"$scratch/mode.s"
expect GnuAsOtherModesAreErrors 2 '' 'mode\.s:2: error: \.code16: p5sim runs 32-bit code only' -- run "$scratch/mode.s"

# Several files, one program: C calling NASM; ld's errors at their files.
expect SeveralFilesRunAsOne 0 'eax=00000007' '' -- run "$examples/outer.c" "$examples/add3.asm"
expect SeveralFilesAreAnalyzed 0 '^ +[0-9]+ +5  [0-9a-f]{8} .*add eax, 3  ; .*add3\.asm$' '' -- \
  analyze "$examples/outer.c" "$examples/add3.asm" --perfect-dcache
expect OneFileNamesNoFile 0 'add edx, dword ptr \[eax\]$' '' -- analyze "$examples/sum.c" --perfect-dcache
expect TheJsonInstructionsNameTheirFile 0 '"file": ".*add3\.asm"' '' -- \
  analyze "$examples/outer.c" "$examples/add3.asm" --json
expect TraceNamesEachFile 0 'add eax, 3 .*; .*add3\.asm:5' '' -- \
  run "$examples/outer.c" "$examples/add3.asm" --trace
expect JsonTraceNamesEachFile 0 '"file": ".*add3\.asm"' '' -- \
  run "$examples/outer.c" "$examples/add3.asm" --trace --json
expect AMissingRoutineIsUndefined 2 '' "undefined reference to .add3'" -- run "$examples/outer.c"
printf 'global add3\nadd3: ret\n' >"$scratch/again.asm"
expect ARoutineTwiceIsAnError 2 '' 'again\.asm:2: error: multiple definition of .add3' -- \
  run "$examples/outer.c" "$examples/add3.asm" "$scratch/again.asm"
keep() { cp "$err" "$scratch/stderr"; }
keep
check LdErrorsNameTheSourcesNotTheObjects fails grep -q 'p5sim-build' "$scratch/stderr"
expect RenderLinksTheLoopsHelpers 0 'mismatching pixels 0' '' -- \
  render --loop "$in/span_call.c" --link "$in/draw.asm" -I "$asm" --scene mesh
expect RenderWithoutTheHelperSaysWhatIsMissing 2 '' "undefined reference to .draw'" -- \
  render --loop "$in/span_call.c" -I "$asm" --scene mesh

# The whole triangle in the simulator: asm/triangle.c calling the loop per scanline.
expect TheTriangleRoutineDrawsTheScene 0 'with the triangle routine in the simulator too: [0-9.]+ .*mismatching pixels 0' '' -- \
  render --loop tmap_6tick --scene cube --triangle "$asm/triangle.c"
expect TheTriangleFigureIsInTheJson 0 '"whole_triangle_mismatched_pixels": 0' '' -- \
  render --loop tmap_6tick --scene cube --triangle "$asm/triangle.c" --json
expect TheTriangleColumnIsInTheTable 0 'tmap_5tick .* [0-9]+\.[0-9]{2}$' '' -- \
  render --loop tmap_6tick --loop tmap_5tick --scene cube --triangle "$asm/triangle.c"
expect APerspectiveLoopIsNotDrawnByTheTriangleRoutine 2 '' 'not a perspective loop' -- \
  render --loop tmap_persp16 --scene cube --triangle "$asm/triangle.c"
expect ATriangleFileWithoutTheRoutineSaysSo 2 '' 'no draw_triangle routine' -- \
  render --loop tmap_6tick --scene cube --triangle "$in/draw.asm"

finish
