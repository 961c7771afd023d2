; fatmap.txt section 9: Sean L. Palmer's loop drawn left to right, esi counting the
; pixels (the author's variant).
;
; REFERENCE: palmer-ltr
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws one 320-pixel
; scanline for `p5sim analyze`). u, v, du and dv (24:8) of the first pixel, packed by
; palmer_packing.inc. Inner loop registers (label .inner):
;   edx = TTYX: texture base (64 KiB aligned), v whole, u whole: the texel address
;   ebx = x0Yy: u fraction, 0 (absorbs v's carries), v whole, v fraction
;   ecx = hmVv: du fraction, m (0, or 0FFh for a negative dv), dv 8.8
;   ebp = 000H: du whole part; eax = 000p, the pixel
;   edi = the pixel before the one to draw (span_dest - 1 at the start), esi = pixels
;   left (> 0): pixels drawn from span_dest to span_dest + span_width - 1.
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel, as fast as the
; right-to-left original; the seed gives no figure.
;   mov al,[edx]   | add ebx,ecx                         -> 1
;   adc edx,ebp    | inc edi                             -> 1  (ADC is PU, 2.2)
;   mov dh,bh      | dec esi                             -> 1
;   mov [edi],al   | jnz .inner                          -> 1  (flags exception 2, 3.6)
; No AGI: edi is written two slots before mov [edi],al, edx two slots before the next
; mov al,[edx].
;
; Where it is not exact 24:8 (the reference span emulates these carries; see
; workloads/reference_spans.h):
; - For a negative dv m = 0FFh, and ecx as a whole is (h + 1) * 2^24 + dv: u's fraction
;   gains 1/256 per pixel, and each time v wraps below 0 the 0 byte borrows 1/256 from it.
; - A positive dv's wraps past 255 collect in the 0 byte; the 256th would reach u.
; - The carry out of u's whole part goes into dh, which mov dh,bh overwrites, unless dh is
;   0FFh (v whole = 255): then it reaches T and the rest of the scanline reads outside the
;   texture (zero in the simulator). A negative du steps by H = 0FFh and carries out of X
;   at almost every pixel, so the texture's last row does it.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 4 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 22.04 +- 0.01
; CHECK: summary.stalls.dcache == 16.18 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.87 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.17 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
; CHECK: workload.stalls_per_pixel.btb_misapplied == 0.76 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 18.91 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.87 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
%include "span_contract.inc"
%include "palmer_packing.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     eax, [left_u]
        shr     eax, 8                  ; u (24:8)
        mov     ebx, [left_v]
        shr     ebx, 8                  ; v (24:8)
        mov     ebp, [du]
        mov     ecx, [dv]
        PALMER_PACKING
        mov     edi, [span_dest]
        dec     edi                     ; before the first pixel
        mov     esi, [span_width]
.inner: mov     al, [edx]               ; get pixel
        add     ebx, ecx                ; step v, and u's fraction
        adc     edx, ebp                ; step u's whole part (+carry)
        inc     edi
        mov     dh, bh                  ; v whole into the address
        dec     esi
        mov     [edi], al               ; plot pixel
        jnz     .inner
        ret
