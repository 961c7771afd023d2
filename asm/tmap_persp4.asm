; REFERENCE: perspective-4-magic
; The segment loops' code (asm/persp_segments.inc) with 4-pixel segments and the
; magic-number conversion: 53-bit precision and rounding to nearest, u and v turned into
; 16:16 by adding 1.5 * 2^36 and storing the double, whose low dword the loop reads
; (P5-TIMING 12.14). The divide costs 33 clocks at that precision, nearly all the 36
; clocks of the 4 pixels it hides behind.
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline 8 times for `p5sim analyze` and `p5sim run` (an
; iteration is one 4-pixel segment).
;
; Prediction, all data in L1 (P5-TIMING.md), per 4-pixel segment:
;   4 pixels of the 16:16 loop, 9 clocks each (asm/tmap_16_16.asm)      -> 36
;   the segment's work, as asm/tmap_persp16.asm derives it, with FSTP m64 (2 clocks, and
;   its value a clock early: 12.6) in place of FISTP (6) -> about 68
;   The FDIV's 33 clocks run under the 36 of the pixels: it starts before them, so only
;   the conversion that follows them can wait for what is left of it.
; About 104 clocks a segment, 26 a pixel: a divide every 4 pixels costs more than the
; pixels themselves. With the scanline's start and end in one `analyze` iteration of 80
; (about 470 clocks more) that makes about 110; the model's figure is 107.6, with 17 clocks
; of waits for the products before the two FSTPs and no FP instruction waiting for the
; unit (fp_busy 0).
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1, then the floor
; and the mesh with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 107.60 +- 0.01
; CHECK: summary.stalls.fp_busy == 0 +- 0
; CHECK: summary.stalls.fp_operand == 16.99 +- 0.01
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 33.01 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.023 +- 0.001
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 126.06 +- 0.01
SEGMENT_PIXELS  equ 4
SEGMENT_SHIFT   equ 2
%define MAGIC_CONVERSION
%include "span_contract.inc"
%include "persp_segments.inc"

start:  PERSPECTIVE_SEGMENTS_START
span:   PERSPECTIVE_SEGMENTS_SPAN
