#!/usr/bin/env bash
# p5sim render end to end: how a loop's failures are reported, the options it validates, the
# scenes that draw nothing, the JSON's errors and parameters, the heatmaps, the screen size.
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh" "$@"

in="$dir/inputs"
# The span files include span_contract.inc: next to them, as a user would have it.
cp "$in"/span_*.asm "$asm/span_contract.inc" "$scratch/"
printf '%%include "span_contract.inc"\nspan: call span\n' >"$scratch/span_call.asm"
printf '%%include "span_contract.inc"\nspan: pop eax\n ret\n' >"$scratch/span_pop.asm"
printf '%%include "span_contract.inc"\nspan: hlt\n' >"$scratch/span_hlt.asm"
# A loop whose u drifts by 1/256 a pixel: its pixels differ from its reference span's.
sed 's/^\(        add     ecx, esi .*\)$/\1\n        inc     ecx/' "$asm/tmap_6tick.asm" >"$scratch/tmap_6tick_broken.asm"
# check writes its own output into $out and $err: keep the last expect's first.
keep() { cp "$out" "$scratch/stdout"; cp "$err" "$scratch/stderr"; }

# A span that never returns stops at the step limit of its call (exit 3), naming the scanline.
expect SpanThatNeverReturnsHitsTheStepLimitPerCall 3 '' \
  'span did not return after 1000 steps' -- render --loop "$scratch/span_inf.asm" --max-steps 1000
keep
check SpanStepLimitNamesTheScanline grep -q 'note: while drawing the scanline y=0 x=0 width=320' "$scratch/stderr"
expect SpanCallingItselfHitsTheStepLimitPerCall 3 '' 'span did not return after 1000 steps' -- \
  render --loop "$scratch/span_call.asm" --max-steps 1000
expect TheDefaultStepLimitStopsARunawaySpan 3 '' 'span did not return after 1000000 steps' -- \
  render --loop "$scratch/span_inf.asm"
expect SpanReturningToZeroLeavesItsCode 3 '' 'span jumped to 0x00000000, outside its code' -- \
  render --loop "$scratch/span_pop.asm"
expect SpanWithoutRetRunsPastTheEndOfItsCode 3 '' 'span ran past the end of its code' -- \
  render --loop "$scratch/span_noret.asm"
expect SpanExecutingHltSaysSo 3 '' 'span executed hlt' -- render --loop "$scratch/span_hlt.asm"
expect UnsupportedInstructionInASpanIsExit2 2 '' "unsupported instruction 'cmove eax, ebx'" -- \
  render --loop "$scratch/span_cmov.asm"
for bad in -1 0 abc 18446744073709551616; do
  expect "MaxStepsMustBePositive($bad)" 2 '' 'max-steps' -- render --loop tmap_6tick --max-steps "$bad"
done

# An aborted loop's JSON has an error object and no clean-looking figures.
expect AbortedLoopJsonHasAnError 3 '"kind": "divide_error"' '' -- render --loop "$scratch/span_div.asm" --json
keep
check AbortedLoopJsonHasNoPixelFigures fails grep -q '"mismatched_pixels"' "$scratch/stdout"
expect AbortedLoopInATableHasItsOwnError 3 '"kind": "divide_error"' '' -- \
  render --loop "$scratch/span_div.asm" --loop tmap_6tick --json
keep
check TheOtherLoopOfTheTableStillReports grep -q '"mismatched_pixels": 0' "$scratch/stdout"
expect TableHeaderCountsTheScenesPixels 3 'scene quad0 \(2 triangles\), 64000 pixels drawn per loop' \
  'divide error' -- render --loop "$scratch/span_div.asm" --loop tmap_6tick
expect TableNamesTheFailure 3 'span_div +\(failed: divide error' '' -- \
  render --loop "$scratch/span_div.asm" --loop tmap_6tick
expect InputErrorsWithJsonPrintAnErrorObject 2 '"kind": "usage"' '' -- \
  render --loop tmap_6tick --scene quad0 --rotate 1,2,3 --json

# The texel error is the loop's only when its pixels match.
expect TexelErrorIsNotMeasuredForALoopThatDiffers 1 'texel error against the exact mappers: not measured' '' -- \
  render --loop "$scratch/span_nop.asm"
expect TexelErrorIsNullInJsonForALoopThatDiffers 1 '"texel_error_mean": null' '' -- \
  render --loop "$scratch/span_nop.asm" --json
expect PerspectiveTexelErrorIsNullInJsonForALoopThatDiffers 1 '"perspective_texel_error_mean": null' '' -- \
  render --loop "$scratch/span_nop.asm" --json
# On the cube's receding faces the perspective yardstick is many texels from the loop.
expect DividesAreInTheJson 0 '"pixels_per_divide": 1\.0' '' -- \
  render --loop tmap_persp_fdiv --scene quad0 --json
expect AnAffineLoopHasNoDivides 0 '"pixels_per_divide": null' '' -- \
  render --loop tmap_16_16 --scene quad0 --json
expect PerspectiveTexelErrorIsInTheJson 0 '"perspective_texel_error_mean": [1-9][0-9]\.' '' -- \
  render --loop tmap_16_16 --scene cube --prestep --json

# The fitted cost never has a negative setup.
expect FittedSetupIsNeverNegative 0 'fitted: [0-9.]+ per pixel \+ [0-9.]+ per scanline' '' -- \
  render --loop tmap_6tick --scene quad90 --perfect-dcache
expect FittedSetupIsNeverNegativeInJson 0 '"setup_ticks_per_scanline": [0-9]' '' -- \
  render --loop tmap_6tick --scene quad45 --json
printf 'v -5 0 3\nv 5 0 3\nv 0 -0.03 3\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 3/3 2/2\nf 1/1 2/2 3/3\n' >"$scratch/row.obj"
expect FitIsOmittedWhenEveryScanlineHasOneWidth 0 'no per-pixel and per-scanline fit: every scanline is' '' -- \
  render --loop tmap_6tick --scene "$scratch/row.obj"

# Scenes that draw nothing say why; huge, infinite or far-off coordinates are input errors.
expect EveryFaceBehindTheCameraIsAWarning 0 'pixels 0' 'warning: .*all 2 faces are behind the camera' -- \
  render --loop tmap_6tick --scene "$in/behind.obj"
expect TheWarningIsInTheJson 0 '"warnings": \[' '' -- render --loop tmap_6tick --scene "$in/behind.obj" --json
expect NegativeDistancePutsTheModelBehindTheCamera 0 'pixels 0' 'behind the camera' -- \
  render --loop tmap_6tick --scene "$in/pyramid.obj" --distance -5
expect EveryFaceCulledIsAWarning 0 'pixels 0' 'warning: .*all 2 faces face away from the camera' -- \
  render --loop tmap_6tick --scene "$in/quad.obj"
expect ObjCoordinatesMustBeBounded 2 '' 'big.obj:1: error: .v. coordinates must be finite and within' -- \
  render --loop tmap_6tick --scene "$in/big.obj"
expect ObjCoordinatesMustBeFinite 2 '' 'huge.obj:1: error: .v. coordinates must be finite' -- \
  render --loop tmap_6tick --scene "$in/huge.obj"
expect DistanceMustBeFinite 2 '' "--distance: 'nan' is not a finite number" -- render --loop tmap_6tick --scene "$in/pyramid.obj" --distance nan
expect DistanceMustBeBounded 2 '' "--distance: 'inf' is not a finite number" -- render --loop tmap_6tick --scene "$in/pyramid.obj" --distance inf
expect RotationMustBeAnAngle 2 '' '--rotate: 1e\+300' -- render --loop tmap_6tick --scene "$in/pyramid.obj" --rotate 1e300,0,0

# Options a scene or mode cannot use are errors; the mesh scenes take a placement.
expect RotateDoesNotApplyToAScreenScene 2 '' 'scene quad45 is made on the screen' -- \
  render --loop tmap_6tick --scene quad45 --rotate 10,20,30
expect DistanceMovesTheBuiltinMesh 0 'a sphere of small triangles turned 20/30/0 degrees at distance 5' '' -- \
  render --loop tmap_6tick --scene mesh --distance 5
keep
check DistanceChangesWhatTheMeshDraws fails grep -q 'pixels 6018,' "$scratch/stdout"
expect PngWithSeveralLoopsPointsToOut 2 '' 'note: with several --loop, --out DIR writes' -- \
  render --loop tmap_6tick --loop tmap_5tick --png "$scratch/x.png"
expect PngAndOutTogetherAreAnError 2 '' '--png and --out both name the pictures' -- \
  render --loop tmap_6tick --png "$scratch/x.png" --out "$scratch/pictures"
expect HeatmapWithSeveralLoopsPointsToOut 2 '' '--heatmap writes one loop' -- \
  render --loop tmap_6tick --loop tmap_5tick --heatmap "$scratch/x.png"

# The machine flags of analyze, and parameters that reproduce the run.
expect NoPairingNeverPairs 0 'pair rate 0\.0%' '' -- render --loop tmap_6tick --no-pairing --perfect-dcache
expect MachineFlagsReachTheMachine 0 '"pairing": false' '' -- \
  render --loop tmap_6tick --no-pairing --no-agi --perfect-btb --perfect-icache --cpu p54c-120 --json
keep
for key in '"no_pairing": true' '"no_agi": true' '"perfect_btb": true' '"perfect_icache": true' '"cpu": "p54c-120"'; do
  check "ParametersHold($key)" grep -q "$key" "$scratch/stdout"
done
expect UnknownCpuIsAUsageError 2 '' 'cpu' -- render --loop tmap_6tick --cpu p55c
expect ParametersHoldThePlacement 0 '"distance": 4' '' -- \
  render --loop tmap_6tick --scene "$in/pyramid.obj" --rotate 10,20,30 --distance 4 --prestep --json
keep
check ParametersHoldTheRotation grep -qzE '"rotate": \[\s*10\.0,\s*20\.0,\s*30\.0\s*\]' "$scratch/stdout"
check ParametersHoldThePrestep grep -q '"prestep": true' "$scratch/stdout"
check ParametersHoldTheStepLimit grep -q '"max_steps": 1000000' "$scratch/stdout"

# libpng's own messages become the one error.
expect CorruptPngIsOneError 2 '' 'corrupt PNG data \(libpng: IDA' -- \
  render --loop tmap_6tick --texture "$in/corrupt_chunk.png"
keep
check LibpngPrintsNothingItself fails grep -q 'libpng error' "$scratch/stderr"

# Heatmaps: per-pixel values on a robust scale; the histogram covers the widths present.
expect HeatmapScaleIsPercentiles 0 'heatmap .*: blue = [0-9]+ up to yellow = [0-9]+ clocks per pixel \(1st to 99th percentile\), gray = not drawn' '' -- \
  render --loop tmap_6tick --scene mesh --heatmap "$scratch/heat.png"
check HeatmapIsWritten test -s "$scratch/heat.png"
expect WidthHistogramCoversWideSpans 0 'scanline widths: 1-[0-9]+:[0-9]+ .* [0-9]+-320:[0-9]+$' '' -- \
  render --loop tmap_6tick --scene quad0 --perfect-dcache

# --size: the screen and the frame buffer; the built-in scenes fill it.
expect SizeScalesTheScene 0 'pixels 307200, mismatching pixels 0' '' -- \
  render --loop tmap_6tick --scene quad0 --size 640x480 --png "$scratch/big.png"
keep
check SizeIsInTheHeader grep -q 'scene quad0 at 640x480 (2 triangles' "$scratch/stdout"
check SizedFrameIsWritten test "$(od -An -tx1 -j16 -N8 "$scratch/big.png" | tr -d ' \n')" = 00000280000001e0
expect SizeIsAParameter 0 '"size": "1024x768"' '' -- render --loop tmap_6tick --scene mesh --size 1024x768 --json
expect SizeNeedsWidthAndHeight 2 '' "--size: '640' is not WIDTHxHEIGHT" -- render --loop tmap_6tick --size 640
expect SizeMustFitTheFrameBuffer 2 '' '--size: 2048x1024 does not fit' -- render --loop tmap_6tick --size 2048x1024
expect SizeHasASmallest 2 '' '--size: 8x200 does not fit: each side 16 to 4096' -- render --loop tmap_6tick --size 8x200
printf '%%include "span_contract.inc"\nspan: ret\nsection .bss\nbig: resb 0xF0000\n' >"$scratch/span_big.asm"
expect CodeAndDataMustStopAtTheVariables 2 '' "the loop's code and data \\(0x00400000-0x004f0003\\) run into the span variables at 0x004e0000" -- \
  render --loop "$scratch/span_big.asm"

# The texel-error image: per pixel against the exact perspective mapper, on a fixed scale.
expect ErrorImageScaleIsFixed 0 'texel-error image .*: texels from the exact perspective mapper, blue = 0.01 or less, red = 1, yellow = 100 or more' '' -- \
  render --loop tmap_persp16 --scene floor --error-image "$scratch/error.png"
check ErrorImageIsWritten test -s "$scratch/error.png"
expect OutWritesTheErrorImages 0 '' '' -- render --loop tmap_6tick --loop tmap_persp8 --scene cube --out "$scratch/pictures"
check OutWroteTheErrorImage test -s "$scratch/pictures/tmap_persp8-error.png"
expect ErrorImageNeedsMatchingPixels 1 '' 'no texel-error image: .*pixels differ from its reference' -- \
  render --loop "$scratch/tmap_6tick_broken.asm" --scene quad0 --error-image "$scratch/broken.png"

finish
