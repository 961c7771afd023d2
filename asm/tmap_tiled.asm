; fatmap.txt section 20: a texture stored as 8x4-texel tiles of one 32-byte cache line
; each, so that walking the texture vertically stays in a line for 4 texels instead of
; leaving it at every texel; the texel address is formed with the seed's bit-gap trick
; in Russel Simmons' reordered tile layout (asm/tiled_texture.inc) and u, v in 16:16,
; the "16:16 bit interpolation in a slick inner loop" the seed leaves to the reader.
;
; REFERENCE: tiled
; Contract: asm/span_contract.inc; the harness stores the texture in the tiled layout
; for this reference. `triangle` spreads the deltas once per triangle into [table];
; `span` draws the scanline left to right; `start` draws one 320-pixel scanline.
; Inner loop registers (TILED_PIXELS): ebx = offset of the current texel, then the texel
; in bl; ecx = u, edx = v spread (tiled_texture.inc), esi = du, ebp = dv spread;
; edi = destination; eax = pixels left (> 0).
;
; Where the seed differs: its conversion keeps Dare Manojlovic's layout (v's low 2 bits
; between u's low 3 and high 5), with a gap in both coordinates and no code to join
; them; with the reordered layout v's bits are contiguous, and the spread forms here
; put ones where the other coordinate's bits go, so that one AND joins u and v. The seed
; gives no figure.
;
; Prediction, all data in L1 (P5-TIMING.md): 6 clocks per pixel.
;   mov bl,[ebx+TEXTURE_BASE] | or ecx,GAP_U             -> 1  (6 bytes each, 3.14)
;   mov [edi],bl   | mov ebx,ecx                         -> 1  (WAR on ebx, 3.3)
;   and ebx,edx    | add ecx,esi                         -> 1  (WAR on ecx)
;   shr ebx,16     | add edx,ebp                         -> 1  (SHR by an immediate is PU)
;   or edx,GAP_V   | inc edi                             -> 1
;   dec eax        | jnz                                 -> 1  (3.6)
; No AGI: shr writes ebx two clocks before the next load through it. The offset takes
; three dependent steps (mov, and, shr) and the load a fourth, so no pixel can take
; fewer than 5 clocks; the 11 instructions fill 6.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 6 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 17.17 +- 0.01
; CHECK: summary.stalls.dcache == 9.23 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.93 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 17.13 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.12 +- 0.01
; CHECK: workload.stalls_per_pixel.btb_misapplied == 0.76 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 21.54 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 4.22 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.12 +- 0.01
%include "span_contract.inc"
%include "tiled_texture.inc"

start:  ONE_SCANLINE
        call    triangle
        call    span
        ret

span:   mov     ecx, [left_u]
        mov     edx, [left_v]
        mov     eax, [table]
        mov     esi, [eax]              ; du spread
        mov     ebp, [eax+4]            ; dv spread
        TILED_START
        mov     edi, [span_dest]
        mov     eax, [span_width]
        TILED_PIXELS inc
        ret
