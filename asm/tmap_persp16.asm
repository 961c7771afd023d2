; REFERENCE: perspective-16
; Perspective-correct mapping as the games after fatmap did it: one FDIV per 16 pixels, u
; and v interpolated linearly in between, the divide for the next segment's end running
; under the current segment's pixels (the code and how: asm/persp_segments.inc).
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline 8 times for `p5sim analyze` and `p5sim run` (an
; iteration is one 16-pixel segment).
;
; Prediction, all data in L1 (P5-TIMING.md), per 16-pixel segment: 222.4 clocks, 13.9 a
; pixel; with one segment in 20 also carrying the scanline's start and end (below), 242.3
; an iteration of `analyze`.
;   16 pixels of the 16:16 loop, 9 clocks each (asm/tmap_16_16.asm's derivation: 7 slots,
;   an AGI, ADD reg,mem 2 clocks), and 2 clocks of bank conflicts (a texel read in the
;   bank of the [dv_seg] read it pairs with, 4.3)                       -> 146
;   the segment's work, 76: its two ends converted (FLD, FMUL, FMUL, FISTP twice: FISTP 6
;   clocks, 12.7, and 16 clocks waiting for the products, 12.1 and 12.6), the next end
;   stepped (FILD, then FLD, FMUL, FADDP three times: each FADDP waits for its FMUL, 12.1),
;   FLD1 2 clocks and the FDIV's issue clock, the integer bookkeeping (about 20 slots and
;   one AGI), two CALLs and their RETs (RET 2 clocks), and 4.5 clocks of mispredicted
;   segment branches (8.11).
;   The FDIV itself is hidden: it needs 19 clocks at single precision (12.3, 12.13) and
;   the 144 clocks of pixels run under it (integer instructions overlap it after its
;   first clock, 12.3), so no FP instruction ever waits for the FP unit (fp_busy 0). Only
;   at the span's start are the divides exposed: the first two, with nothing to hide
;   behind, cost 2 x 19 plus their conversions; with the two FLDCWs (8 clocks each, 12.7)
;   and the rest of a scanline's start and end its first segment takes about 620 clocks.
;   On the mesh's scanlines of one or two pixels that is most of the cost (120 clocks a
;   pixel there, against 21 on the floor).
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then the floor and the mesh with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 242.34 +- 0.01
; CHECK: summary.stalls.fp_busy == 0 +- 0
; CHECK: summary.stalls.fp_operand == 19.37 +- 0.01
; CHECK: summary.stalls.agi == 16.89 +- 0.01
; CHECK: summary.stalls.bank == 1.87 +- 0.01
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 21.10 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.039 +- 0.001
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 119.78 +- 0.01
SEGMENT_PIXELS  equ 16
SEGMENT_SHIFT   equ 4
%include "span_contract.inc"
%include "persp_segments.inc"

start:  PERSPECTIVE_SEGMENTS_START
span:   PERSPECTIVE_SEGMENTS_SPAN
