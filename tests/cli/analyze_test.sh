#!/usr/bin/env bash
# p5sim analyze: which loop is measured, bounded memory, errors of the run, and the views.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"
in="$dir/inputs"
l1=(--perfect-dcache --perfect-icache)

# --- Which loop is measured (W2, W3) ---
# nested.asm: the outer branch is the last backward one; it runs 10 times, then `ret`.
expect ExitTailIsNotAnIteration 0 'Iterations: +10 \(warm-up 2, steady 8\)' '' -- \
  analyze "$in/nested.asm" "${l1[@]}"
expect SteadyStateOfNestedLoopIsTheRow 0 'Clocks per iteration: +207\.00 steady' '' -- \
  analyze "$in/nested.asm" "${l1[@]}"
expect ReportNamesTheDefiningBranch 0 'Loop: +an iteration is one execution of jne 0x40000a at 0x0040001c \(line 11\), the last backward branch' '' -- \
  analyze "$in/nested.asm" "${l1[@]}"
expect ReportSaysTheCodeStoppedEarly 0 'Stopped early: +the code returned after 10 of 100 iterations; warm-up 2 instead of 10' \
  'note: the code stopped \(returned\) after 10 of 100' -- analyze "$in/nested.asm" "${l1[@]}"
expect CallInLoopTailExcluded 0 '^5\.00$' '' -- analyze "$in/callsub.asm" --iterations 200 --ticks-only
expect JsonSaysWhichBranchAndThatItStopped 0 '"executions": 10' '' -- analyze "$in/nested.asm" --json
expect JsonSaysStoppedEarly 0 '"by": "returned"' '' -- analyze "$in/nested.asm" --json
expect LoopLabelPicksTheInnerLoop 0 'Clocks per iteration: +2\.00 steady' '' -- \
  analyze "$in/nested.asm" "${l1[@]}" --loop-label .px
expect LoopLabelIsReported 0 'the last backward branch to \.px' '' -- \
  analyze "$in/nested.asm" "${l1[@]}" --loop-label .px
expect LoopLabelUnknownIsAUsageError 2 '' "no label '.nope'" -- analyze "$in/nested.asm" --loop-label .nope
expect LoopLabelWithoutBackwardBranchIsAUsageError 2 '' "no backward jmp, jcc or loop to 'start'" -- \
  analyze "$in/nested.asm" --loop-label start
expect RegionMarkersPickTheirLoop 0 'of region pixels \(lines 5-10\)' '' -- \
  analyze "$in/nested_region.asm" "${l1[@]}"
expect RegionMarkersMeasureTheInnerLoop 0 '^2\.00$' '' -- \
  analyze "$in/nested_region.asm" "${l1[@]}" --ticks-only
printf 'start: mov ecx, 3\n; P5SIM-BEGIN\n.l: dec ecx\n jnz .l\n ret\n' >"$scratch/open_region.asm"
expect RegionWithoutEndIsAnInputError 2 '' 'open_region.asm:2: error: P5SIM-BEGIN without a P5SIM-END' -- \
  analyze "$scratch/open_region.asm"
printf 'start: mov ecx, 3\n; P5SIM-BEGIN\n.l: dec ecx\n; P5SIM-END\n jnz .l\n ret\n' >"$scratch/no_branch_region.asm"
expect RegionWithoutBackwardBranchIsAnInputError 2 '' 'holds no backward jmp' -- \
  analyze "$scratch/no_branch_region.asm"
expect WarmupNotBelowIterationsIsAUsageError 2 '' '--warmup 6 leaves no steady iteration of --iterations 5' -- \
  analyze "$in/callsub.asm" --iterations 5 --warmup 6
# A loop that leaves before its branch ever runs has no iteration: no steady figure.
printf 'start: jecxz .out\n.l: dec ecx\n jnz .l\n.out: ret\n' >"$scratch/never.asm"
expect NoSteadyStateIsNotTheColdFigure 0 'Clocks per iteration: +n/a \(no steady iteration\)' 'no steady state' -- \
  analyze "$scratch/never.asm" --reg ecx=0
expect NoSteadyStateIsNullInJson 0 '"ticks_per_iteration": null' '' -- analyze "$scratch/never.asm" --reg ecx=0 --json
expect NoSteadyStateTicksOnlyIsNa 0 '^n/a$' '' -- analyze "$scratch/never.asm" --reg ecx=0 --ticks-only

# --- Bounded memory (C4, C8) ---
bounded LongInitLoopRunsInBoundedMemory \
  "ulimit -v 1000000; '$p5sim' analyze '$in/spin_before_loop.asm' --ticks-only | grep -qx 2.00"
bounded ManyIterationsRunInBoundedMemory \
  "ulimit -v 200000; '$p5sim' analyze '$in/long.asm' --iterations 30000000 --ticks-only | grep -qx 2.00"
expect SpinStopsAtTheStepLimit 3 '' 'step limit of 10000000 reached' -- \
  analyze "$in/spin_self.asm" --max-steps 10000000
bounded SpinStopsInBoundedMemory \
  "ulimit -v 1000000; '$p5sim' analyze '$in/spin_self.asm' --max-steps 20000000; [ \$? -eq 3 ]"
expect TimelineIterationsAreCapped 2 '' 'timeline-max-iterations' -- \
  analyze "$in/long.asm" --iterations 3000 --timeline --timeline-max-iterations 3000000
expect TimelineCyclesAreCapped 2 '' 'timeline-max-cycles' -- \
  analyze "$in/long.asm" --timeline --timeline-max-cycles 100000
check TimelineWidthIsCappedByMaxCycles bash -c \
  "'$p5sim' analyze '$in/long.asm' --iterations 3000 --timeline --timeline-max-iterations 1000 --timeline-max-cycles 50 |
   awk '/^iter  idx/ { grid = 1; next } grid { if (length(\$0) > 100) bad = 1; rows++ } END { exit bad || rows == 0 }'"

# --- Errors of the run (W9) ---
expect WildJumpIsAFetchFault 3 '' 'wildjmp.asm:2: error: jump to 0xdeadbeef, which holds no code' -- analyze "$in/wildjmp.asm"
check WildJumpPrintsNoHalfReport bash -c "! '$p5sim' analyze '$in/wildjmp.asm' 2>/dev/null | grep -q Iterations"
expect WildJumpJsonHasTheError 3 '"kind": "fetch_fault"' '' -- analyze "$in/wildjmp.asm" --json
check WildJumpJsonIsOneDocument bash -c "'$p5sim' analyze '$in/wildjmp.asm' --json 2>/dev/null | python3 -m json.tool >/dev/null"
expect RecursionOverTheCodeIsReported 3 '' 'recurse.asm:[0-9]+: error: ' -- analyze "$in/recurse.asm"
printf 'start: mov eax, 1\n add eax, 2\n' >"$scratch/no_ret.asm"
expect RunningOffTheEndIsAFetchFault 3 '' 'execution ran past the end of the code' -- analyze "$scratch/no_ret.asm"
# hlt ends the run and is not counted as executed, by run and analyze alike (U15).
printf 'start: mov eax, 1\n hlt\n' >"$scratch/hlt.asm"
expect HltIsNotCountedInRun 0 '^instructions: 1$' '' -- run "$scratch/hlt.asm"
expect HltIsNotCountedInAnalyze 0 '"instructions": 1,' '' -- analyze "$scratch/hlt.asm" --json
# Each REP iteration is a step of the executor, and an instruction of analyze's count.
printf 'start: cld\n mov edi, 0x600000\n mov ecx, 5\n rep stosd\n ret\n' >"$scratch/rep.asm"
check RepIterationsCountAsTheExecutorCountsThem bash -c \
  "run=\$('$p5sim' run '$scratch/rep.asm' | sed -n 's/^instructions: //p')
   analyzed=\$('$p5sim' analyze '$scratch/rep.asm' --iterations 1 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)[\"summary\"][\"instructions\"])')
   [ -n \"\$run\" ] && [ \"\$run\" = \"\$analyzed\" ]"

# --- What ran, not the file's text (W10) ---
expect SelfModifiedCodeShowsWhatRan 0 '3\* +4  0040000c  UV +1 +3 .*add eax, 5' '' -- \
  analyze "$in/smc.asm" --perfect-dcache
expect FilesCodeThatNeverRanShowsZero 0 ' 2 +4  0040000c  UV +1 +0 .*add eax, 1' '' -- \
  analyze "$in/smc.asm" --perfect-dcache
printf '\x90\x90\x90\x90\x90\x90\x90\x90\x90\x90\x90' >"$scratch/nops11.bin"
expect MemOverTheCodeShowsWhatRan 0 '0040000a  UV +1 +1 .*nop' "note: --mem loads over the file's code" -- \
  analyze "$in/readhi.asm" --mem 0x400000="$scratch/nops11.bin" --iterations 1
expect MemOverTheCodeJsonHasVersions 0 '"version": 1' '' -- \
  analyze "$in/readhi.asm" --mem 0x400000="$scratch/nops11.bin" --iterations 1 --json
# Code rewritten with a new immediate every iteration: the versions kept are capped.
printf 'start: mov ecx, 5000\nagain: mov [patch+1], ecx\npatch: mov eax, 0\n dec ecx\n jnz again\n ret\n' >"$scratch/rewrite.asm"
check RewrittenCodeKeepsAtMostItsVersionBudget bash -c \
  "'$p5sim' analyze '$scratch/rewrite.asm' --iterations 5000 --perfect-dcache >'$scratch/rewrite.txt' &&
   grep -q 'more than 4096 versions ran' '$scratch/rewrite.txt' &&
   [ \$(grep -cE '^ *[0-9]+\\* ' '$scratch/rewrite.txt') -eq 4096 ]"

# --- Views ---
expect SummarySaysWhichFiguresAreSteady 0 'Pair rate: +100\.0% steady, 99\.[0-9]% whole run' '' -- \
  analyze "$in/memcpy.asm" --iterations 256
expect SummaryGivesSteadyInstructionsPerIteration 0 'Instructions: +8\.00 per steady iteration; [0-9]+ in the whole run' '' -- \
  analyze "$in/memcpy.asm" --iterations 256
expect InstructionTableHasLineExecutedAndAloneCounts 0 '^ +2 +4  00400008  UV +1 +2 +100\.0 +0\.0 +1  first_execution 1 ' '' -- \
  analyze "$dir/agi.asm" --iterations 2 --warmup 1
expect PairsFoldAMultiCycleSlot 0 '^ +3-59  \.\.\. .*dcache: the slot takes 58 clocks' '' -- \
  analyze "$asm/tmap_6tick.asm" --pairs
check PairsFoldLeavesOneRowPerReason bash -c \
  "[ \$('$p5sim' analyze '$asm/tmap_6tick.asm' --pairs | grep -c 'dcache: the slot takes') -eq 1 ]"
# The V column starts where its header does, however long the U instruction.
check PairsColumnsHoldLongOperands bash -c \
  "'$p5sim' analyze '$asm/tmap_6tick.asm' --pairs --perfect-dcache | awk '
     /^ +clock  U pipe/ { col = index(\$0, \"V pipe\"); next }
     col && /dword ptr \\[0x4e001c\\]/ { if (substr(\$0, col - 1, 1) != \" \" || substr(\$0, col, 1) == \" \") exit 1; seen = 1 }
     END { exit !seen }'"
expect TimelineDrawsDcacheStalls 0 'D = waiting for a data line fill' '' -- \
  analyze "$asm/tmap_6tick.asm" --timeline --timeline-max-iterations 2 --timeline-max-cycles 1000
expect TimelineDrawsWriteBufferStallsWithTheirGlyph 0 'UWWWWWWWW +mov dword ptr \[0x4e0008\], 0x100000' '' -- \
  analyze "$asm/tmap_6tick.asm" --timeline --timeline-max-iterations 2 --timeline-max-cycles 1000
expect TimelineRowsShowTheIteration 0 '^ +1 +[0-9]+  .*jne' '' -- \
  analyze "$asm/tmap_6tick.asm" --timeline --timeline-max-iterations 2 --timeline-max-cycles 1000
check JsonHasNoTimelineWithoutTheFlag bash -c "! '$p5sim' analyze '$dir/agi.asm' --json | grep -q '\"timeline\"'"
expect JsonHasTheTimelineWithTheFlag 0 '"timeline": \[' '' -- analyze "$dir/agi.asm" --json --timeline
check BottleneckKeysAreSnakeCase bash -c \
  "'$p5sim' analyze '$dir/agi.asm' --json --bottlenecks | python3 -c '
import json, re, sys
b = json.load(sys.stdin)[\"bottlenecks\"]
sys.exit(not b or any(not re.fullmatch(\"[a-z0-9_]+\", k) for k in b))'"
# The views print in the registry's order (sim/report/view_registry.cpp), whatever the
# order of their flags; the memory view's whole-run counters are labelled as such.
check ViewsPrintInTheRegistryOrder bash -c \
  "'$p5sim' analyze '$dir/agi.asm' --bottlenecks --timeline --pairs --memory | awk '
     /^Stall clocks per iteration \\(steady\\):\$/ && !n { order = order \"s\"; n = 1 }
     /^  idx  line/ { order = order \"i\" }
     /^Per instruction, over the whole run/ { order = order \"m\" }
     /^Counters of the whole run \\(warm-up included\\):\$/ { order = order \"c\" }
     /^iteration [0-9]+ \\(clocks counted from its first\\)/ { order = order \"p\" }
     /^Legend:/ { order = order \"t\" }
     /^Bottlenecks:/ { order = order \"b\" }
     END { exit order != \"simcptb\" }'"
expect TicksOnlyWithJsonIsAUsageError 2 '' 'excludes' -- analyze "$dir/agi.asm" --ticks-only --json
expect ParametersHoldMem 0 '"file": ".*nops11.bin"' '' -- \
  analyze "$in/readhi.asm" --mem 0x400000="$scratch/nops11.bin" --iterations 1 --json
expect ParametersHoldLoopLabel 0 '"loop_label": "\.px"' '' -- analyze "$in/nested.asm" --loop-label .px --json
expect ParametersHoldMachineFlags 0 '"perfect_icache": true' '' -- analyze "$in/nested.asm" --perfect-icache --json

# --- Bottlenecks cover the memory system ---
# PATTERN=... bottleneck NAME ARGS...: PATTERN in the --bottlenecks table of `analyze ARGS`.
bottleneck() {
  local name="$1"
  shift
  check "$name" bash -c '"$0" analyze "$@" --bottlenecks | sed -n "/^Bottlenecks/,\$p" | grep -qE "$PATTERN"' \
    "$p5sim" "$@"
}
export PATTERN='^  dcache +[1-9][0-9]*\.[0-9]+$'; bottleneck BottlenecksShowDcache "$in/memcpy.asm" --iterations 256
export PATTERN='^  write_buffers +[1-9][0-9]*\.[0-9]+$'; bottleneck BottlenecksShowWriteBuffers "$in/memcpy.asm" --iterations 256
export PATTERN='^  multi_cycle +[1-9][0-9]*\.[0-9]+$'; bottleneck BottlenecksShowMultiCycle "$asm/tmap_6tick.asm" "${l1[@]}"
export PATTERN='^  pairing_rules +[1-9][0-9]*\.[0-9]+$'; bottleneck BottlenecksShowPairingRules "$asm/rules/raw.asm" "${l1[@]}"
export PATTERN='^  icache +[0-9]+\.[0-9]+$'; bottleneck BottlenecksShowIcache "$in/memcpy.asm"
export PATTERN='^  fp_waits +17\.00$'; bottleneck BottlenecksShowFpWaits "$asm/rules/fpu_precision_fixed.asm" "${l1[@]}"

# What the FP unit does while the integer instructions issue (12.3): an FP unit column in
# --pairs when the iteration divides, the divide's clocks as ':' in --timeline.
expect PairsShowWhichClockOfTheDivideEachRowRuns 0 'adc bh, dh +mov byte ptr \[edi \+ 3\], al +fdiv 19 of 19' '' -- \
  analyze "$asm/tmap_persp_unrolled.asm" --perfect-dcache --pairs
expect PairsTimeTheDivideAtItsPrecision 0 'fdiv 33 of 33' '' -- \
  analyze "$asm/tmap_persp4.asm" --perfect-dcache --pairs
expect PairsOfIntegerCodeHaveNoFpUnitColumn 0 'V pipe +why nothing paired' '' -- \
  analyze "$asm/tmap_6tick.asm" --perfect-dcache --pairs
expect TimelineShowsTheDivideRunning 0 'U:{38} +fdiv st\(3\)' '' -- \
  analyze "$asm/tmap_persp_fdiv.asm" --perfect-dcache --timeline --timeline-max-iterations 2 --timeline-max-cycles 1000
expect TimelineLegendNamesTheFpUnit 0 ': = a divide or square root still running in the FP unit' '' -- \
  analyze "$asm/tmap_persp_fdiv.asm" --perfect-dcache --timeline

finish
