; REFERENCE: perspective-8
; The 16-pixel loop's code (asm/persp_segments.inc) with 8-pixel segments: twice the
; divides, each still hidden under the pixels between them, for u and v closer to the
; perspective-correct ones.
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline 8 times for `p5sim analyze` and `p5sim run` (an
; iteration is one 8-pixel segment).
;
; Prediction, all data in L1 (P5-TIMING.md), per 8-pixel segment:
;   8 pixels of the 16:16 loop, 9 clocks each (asm/tmap_16_16.asm)      -> 72
;   the segment's work, as asm/tmap_persp16.asm derives it: the two ends converted, the
;   next end stepped, FLD1 and the FDIV's issue, the bookkeeping, two CALLs and RETs, and
;   the mispredicted segment branches                                   -> about 76
;   The FDIV's 19 clocks still run under the 72 clocks of pixels, so none is exposed
;   (fp_busy 0) but the span's first two, as in the 16-pixel loop.
; About 148 clocks a segment, 18.5 a pixel: the segment's work is now 9.5 clocks a pixel
; instead of 4.8. One iteration of `analyze` in 40 also carries the scanline's start and
; end (about 470 clocks more, asm/tmap_persp16.asm), which makes about 160 on average; the
; model's figure is 155.7.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1, then the floor
; and the mesh with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 155.69 +- 0.01
; CHECK: summary.stalls.fp_busy == 0 +- 0
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 25.65 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.039 +- 0.001
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 119.67 +- 0.01
SEGMENT_PIXELS  equ 8
SEGMENT_SHIFT   equ 3
%include "span_contract.inc"
%include "persp_segments.inc"

start:  PERSPECTIVE_SEGMENTS_START
span:   PERSPECTIVE_SEGMENTS_SPAN
