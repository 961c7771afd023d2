#!/usr/bin/env bash
# End-to-end checks of what p5sim accepts as input: NASM sections, the program file, NASM's
# errors, --mem files, --entry, numeric options and file names that are not UTF-8.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
in="$dir/inputs"
# Every NASM temporary folder must be gone after each run, whatever its outcome.
export TMPDIR="$scratch/tmp"
mkdir -p "$TMPDIR"

# ---- NASM sections (laid out after the code; .bss zeroed and mapped) ----
expect SectionDataIsLaidOutAfterTheCode 0 'eax=00000005' '' -- run "$in/sect.asm"
expect BssIsMappedAndZeroedInStrictMode 0 'exit: returned' '' -- run "$in/bss.asm" --strict-memory
expect AnalyzeRunsTheReviewsSectAsm 0 'Clocks per iteration' '' -- analyze "$in/sect.asm"
expect AnalyzeRunsTheReviewsBssAsm 0 'Clocks per iteration' '' -- analyze "$in/bss.asm" --strict-memory
expect SectionsInEveryOrderRun 0 '"eax": 42' '' -- run "$in/sections.asm" --strict-memory --json
expect SectionsInEveryOrderRunEbx 0 '"ebx": 7' '' -- run "$in/sections.asm" --strict-memory --json
expect CodeInASecondSectionMapsToItsLine 0 '^00400034 .*mov ebx, .*; line 22$' '' -- \
  run "$in/sections.asm" --trace
expect EntryInASecondSection 0 'instructions: 2' '' -- run "$in/sections.asm" --entry helper
expect AnalyzeRunsCodeInEverySection 0 'mov ebx, dword ptr \[0x400030\]' '' -- \
  analyze "$in/sections.asm" --iterations 1
expect CheckRunsFilesWithSections 0 '3 passed, 0 failed' '' -- check "$in/sections.asm"
cp "$asm/span_contract.inc" "$scratch/"
{ cat "$asm/tmap_6tick.asm"; printf 'section .data\nunused: dd 1\nsection .bss\nspare: resd 4\n'; } \
  >"$scratch/tmap_sections.asm"
expect RenderRunsALoopWithSections 0 'mismatching pixels 0' '' -- render --loop "$scratch/tmap_sections.asm"

# ---- the program file ----
expect Bits16IsAnErrorAtItsLine 2 '' 'b16.asm:1: error: bits 16: p5sim runs 32-bit code only' -- \
  run "$in/b16.asm"
expect Bits64IsAnErrorAtItsLine 2 '' 'b64b.asm:1: error: bits 64: p5sim runs 32-bit code only' -- \
  run "$in/b64b.asm"
printf 'start: nop\n[bits 16]\n ret\n' >"$scratch/rawbits.asm"
expect RawBitsIsAnErrorAtItsLine 2 '' 'rawbits.asm:2: error: p5sim runs 32-bit code only' -- \
  analyze "$scratch/rawbits.asm"
: >"$scratch/empty.asm"
expect EmptyFileIsAnInputError 2 '' 'empty.asm: error: no code in this file' -- run "$scratch/empty.asm"
expect EmptyFileIsAnInputErrorForAnalyze 2 '' 'no code in this file' -- analyze "$scratch/empty.asm"
printf '; nothing but a comment\n' >"$scratch/comment.asm"
expect CommentOnlyFileIsAnInputError 2 '' 'no code in this file' -- run "$scratch/comment.asm"
printf 'section .data\nx: dd 5\n' >"$scratch/data_only.asm"
expect DataOnlyFileIsAnInputError 2 '' 'note: it holds only data sections' -- run "$scratch/data_only.asm"
printf 'start: db 0xb8, 1, 0, 0, 0, 0xc3\n' >"$scratch/db_code.asm"
expect CodeWrittenAsDbRuns 0 '"eax": 1,' '' -- run "$scratch/db_code.asm" --json
mkdir -p "$scratch/folder.asm"
expect DirectoryIsAnInputError 2 '' 'folder.asm: error: is a directory' -- run "$scratch/folder.asm"
expect DirectoryIsAnInputErrorForAnalyze 2 '' 'is a directory' -- analyze "$scratch/folder.asm"
cp "$dir/add.asm" "$scratch/-dash.asm"
printf 'start: frobnicate eax\n' >"$scratch/-bad.asm"
p5sim=$(realpath "$p5sim")
cd "$scratch" || exit 1
expect FileNameStartingWithADash 0 'eax=00000001' '' -- run -- -dash.asm
expect FileNameStartingWithADashInErrors 2 '' '^-bad.asm:1: error:' -- run -- -bad.asm
cd - >/dev/null || exit 1

# ---- NASM's errors: each at its own line ----
printf 'start: mov eax, 1\n  foo eax\n  mov ebx, [ecx+edx*3]\n  ret\n' >"$scratch/two_errors.asm"
expect FirstNasmErrorAtItsLine 2 '' '^.*two_errors.asm:2: error: parser: instruction expected$' -- \
  run "$scratch/two_errors.asm"
expect SecondNasmErrorAtItsOwnLine 2 '' '^.*two_errors.asm:3: error: invalid 32-bit effective address$' -- \
  run "$scratch/two_errors.asm"
cp "$err" "$scratch/two_errors.txt"
check NasmErrorsAreNotNotes fails grep -q 'note:' "$scratch/two_errors.txt"
long_name=$(head -c 200000 /dev/zero | tr '\0' a)
printf 'start: mov eax, [%s]\n ret\n' "$long_name" >"$scratch/long_symbol.asm"
expect NasmErrorWithAVeryLongLineIsAnError 2 '' 'long_symbol.asm:1: error: symbol `aaa' -- \
  run "$scratch/long_symbol.asm"

# ---- --mem ----
expect MemDirectoryIsNotARegularFile 2 '' 'error: --mem: is a directory, not a regular file' -- \
  run "$in/readhi.asm" --mem 0x500000="$scratch"
expect MemDeviceIsNotARegularFile 2 '' 'error: --mem: not a regular file' -- \
  run "$in/readhi.asm" --mem 0x10000000=/dev/zero
truncate -s 5G "$scratch/big5g.bin"
expect MemLargerThanTheAddressSpace 2 '' 'larger than the 4 GiB address space' -- \
  run "$in/readhi.asm" --mem 0x10000000="$scratch/big5g.bin"
rm -f "$scratch/big5g.bin"
expect MemRunsPastTheTopOfMemory 2 '' '16 bytes from 0xfffffff8 runs past 0xFFFFFFFF' -- \
  run "$in/readhi.asm" --mem 0xfffffff8="$in/nops.bin"
expect MemMissingFile 2 '' 'nowhere.bin: error: --mem: no such file' -- \
  run "$in/readhi.asm" --mem 0x500000="$scratch/nowhere.bin"
# The 16 NOPs run off the end of the code: analyze reports that as a fetch fault.
expect MemOverTheImageWarns 3 '' \
  'warning: --mem .*nops.bin at 0x00400000-0x0040000f overlaps the program image of .*readhi.asm at 0x00400000-0x0040000b' -- \
  analyze "$in/readhi.asm" --mem 0x400000="$in/nops.bin" --iterations 1
expect MemOverImageDataWarnsInRun 0 'eax=90909090' 'warning: --mem .*overlaps the program image' -- \
  run "$in/sect.asm" --mem 0x400008="$in/nops.bin"
expect MemOverBssDoesNotWarn 0 'eax=90909090' '' -- run "$in/bss.asm" --mem 0x400008="$in/nops.bin"
cp "$err" "$scratch/bss.txt"
check MemOverBssPrintsNothing test ! -s "$scratch/bss.txt"
expect MemBadAddress 2 '' "error: --mem 010=.*: the address '010' has a leading zero" -- \
  run "$in/readhi.asm" --mem 010="$in/nops.bin"

# ---- --entry with a local label ----
expect EntryLocalLabelWithoutItsParent 0 'instructions: 1$' '' -- run "$in/sections.asm" --entry .done
printf 'start: mov eax, 1\n.l: ret\nother: mov eax, 2\n.l: ret\n' >"$scratch/two_locals.asm"
expect EntryAmbiguousLocalLabelListsTheCandidates 2 '' \
  'error: --entry .l: the local label is in several places, name one of: other.l, start.l' -- \
  run "$scratch/two_locals.asm" --entry .l
expect EntryFullLocalName 0 'eax=00000000' '' -- run "$scratch/two_locals.asm" --entry other.l

# ---- numeric options ----
expect MaxStepsNegative 2 '' "^error: --max-steps: '-1' is negative; the value must be at least 1$" -- \
  run "$dir/runaway.asm" --max-steps -1
expect MaxStepsOverflow 2 '' "--max-steps: '18446744073709551616' is too large" -- \
  run "$dir/runaway.asm" --max-steps 18446744073709551616
expect MaxStepsJunk 2 '' "--max-steps: '99999999999999999999999' is too large" -- \
  analyze "$dir/add.asm" --max-steps 99999999999999999999999
expect MaxStepsZero 2 '' "--max-steps: '0' is too small; the value must be at least 1" -- \
  run "$dir/add.asm" --max-steps 0
expect MaxStepsHex 3 '' 'step limit of 16 reached' -- run "$dir/runaway.asm" --max-steps 0x10
expect IterationsZeroMustBeAtLeastOne 2 '' "^error: --iterations: '0' is too small; the value must be at least 1$" -- \
  analyze "$dir/add.asm" --iterations 0
cp "$err" "$scratch/iterations.txt"
check IterationsMessageHasNoDblMax fails grep -q '179769' "$scratch/iterations.txt"
expect IterationsNegative 2 '' "--iterations: '-1' is negative" -- analyze "$dir/add.asm" --iterations -1
expect IterationsOverflow 2 '' "--iterations: '4294967296' is too large; the value must be at most 4294967295" -- \
  analyze "$dir/add.asm" --iterations 4294967296
expect IterationsJunk 2 '' "--iterations: '12x' is not a whole number" -- analyze "$dir/add.asm" --iterations 12x
expect IterationsLeadingZero 2 '' "--iterations: '010' has a leading zero" -- analyze "$dir/add.asm" --iterations 010
expect IterationsDecimal 0 'Iterations: +10 ' '' -- analyze "$dir/add.asm" --iterations 10
expect WarmupNegative 2 '' "--warmup: '-3' is negative" -- analyze "$dir/add.asm" --warmup -3
expect WarmupZero 0 'warm-up 0' '' -- analyze "$dir/add.asm" --warmup 0
expect TimelineMaxIterationsJunk 2 '' "--timeline-max-iterations: 'many' is not a whole number" -- \
  analyze "$dir/add.asm" --timeline-max-iterations many
expect DistanceNotFinite 2 '' "--distance: 'inf' is not a finite number" -- \
  render --loop tmap_6tick --distance inf
expect DistanceJunk 2 '' "--distance: '3m' is not a number" -- render --loop tmap_6tick --distance 3m
expect RotateJunk 2 '' "--rotate: 'x' is not a number" -- render --loop tmap_6tick --rotate 1,x,3
expect RegNegativeIsTwosComplement 0 'esi=fffffec0' '' -- run "$dir/add.asm" --reg esi=-320
expect RegMinusOne 0 '"ebx": 4294967295' '' -- run "$dir/add.asm" --reg ebx=-1 --json
expect RegMostNegative 0 'ecx=80000000' '' -- run "$dir/add.asm" --reg ecx=-2147483648
expect RegBelowMostNegative 2 '' "--reg ecx=-2147483649: '-2147483649' is not a 32-bit value" -- \
  run "$dir/add.asm" --reg ecx=-2147483649
expect RegTooLarge 2 '' "--reg ecx=0x100000000: '0x100000000' is too large" -- \
  run "$dir/add.asm" --reg ecx=0x100000000
expect RegLeadingZero 2 '' "--reg ecx=010: '010' has a leading zero" -- run "$dir/add.asm" --reg ecx=010
expect RegNameNotAscii 2 '' 'unknown register' -- run "$dir/add.asm" --reg "$(printf '\xe9')ax=1"

# ---- file names that are not UTF-8 (Latin-1 é, a stray 0xff) ----
latin1="$scratch/latin1_$(printf '\xe9').asm"
cp "$dir/add.asm" "$latin1"
expect Latin1NameRun 0 'exit: returned' '' -- run "$latin1"
expect Latin1NameRunJson 0 '"reason": "returned"' '' -- run "$latin1" --json
expect Latin1NameAnalyze 0 'Clocks per iteration' '' -- analyze "$latin1"
expect Latin1NameAnalyzeJson 0 '"file": ".*latin1_' '' -- analyze "$latin1" --json
cp "$out" "$scratch/analyze.json"
check Latin1NameAnalyzeJsonReplacesTheByte grep -q "latin1_$(printf '\xef\xbf\xbd').asm" "$scratch/analyze.json"
printf 'start: mov eax, 1\n  frobnicate eax\n' >"$scratch/bad_$(printf '\xe9').asm"
expect Latin1NameNasmError 2 '' 'asm:2: error: parser: instruction expected' -- analyze "$scratch/bad_$(printf '\xe9').asm" --json
loop="$scratch/loop_$(printf '\xff').asm"
cp "$asm/tmap_6tick.asm" "$loop"
expect Latin1NameRenderJson 0 '"loop": ".*loop_' '' -- render --loop "$loop" --json
cp "$out" "$scratch/render.json"
check Latin1NameRenderJsonReplacesTheByte grep -q "loop_$(printf '\xef\xbf\xbd').asm" "$scratch/render.json"
texture="$scratch/tex_$(printf '\xff').png"
cp "$in/gray256.png" "$texture"
expect Latin1TextureRenderJson 0 '"texture": ".*tex_' '' -- render --loop tmap_6tick --texture "$texture" --json
expect Latin1TextureRender 0 'texture .*tex_' '' -- render --loop tmap_6tick --texture "$texture"
mkdir -p "$scratch/checked"
checked="$scratch/checked/sections_$(printf '\xe9').asm"
cp "$in/sections.asm" "$checked"
expect Latin1NameCheck 0 '3 passed, 0 failed' '' -- check "$checked"
expect Latin1NameCheckDirectory 0 '3 passed, 0 failed' '' -- check "$scratch/checked"

check NasmTemporaryFoldersAreRemoved test -z "$(ls -A "$TMPDIR")"
# Past line 999999 NASM's listing widens its line-number column: lines still map.
{ yes '' | head -1000000; printf 'start: mov eax, 1\n add eax, 2\n ret\n'; } > "$scratch/million.asm"
expect lines_past_a_million_map_to_their_source 0 'add eax, 2 +eax=00000003 +; line 1000002$' '' -- \
  run "$scratch/million.asm" --trace

finish
