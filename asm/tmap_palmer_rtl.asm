; fatmap.txt section 9: Sean L. Palmer's loop, drawing from the right end of the scanline.
; u and v whole and fractional parts packed so that one add/adc pair steps both.
; Seed: "the following 4 tick loop".
;
; REFERENCE: palmer-rtl
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws one 320-pixel
; scanline for `p5sim analyze`). The setup multiplies, as tmap_4tick_rtl.asm does, to get
; u and v (24:8) at the last pixel, and steps by -du, -dv; palmer_packing.inc packs them.
; Inner loop registers (label .L):
;   edx = TTYX: texture base (64 KiB aligned), v whole, u whole: the texel address
;   ebx = x0Yy: u fraction, 0 (absorbs v's carries), v whole, v fraction
;   ecx = hmVv: step fraction of u, m (0, or 0FFh for a negative v step), v step 8.8
;   ebp = 000H: step whole part of u; eax = 000p, the pixel
;   edi = one past the pixel to draw (D = span_dest + span_width at the start),
;   esi = span_dest (E): pixels drawn from span_dest + span_width - 1 down to span_dest.
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   mov al,[edx]   | add ebx,ecx                         -> 1
;   adc edx,ebp    | dec edi                             -> 1  (ADC is PU, 2.2; flags of
;                                                              dec do not matter to adc)
;   mov dh,bh      | cmp edi,esi                         -> 1
;   mov [edi],al   | jne .L                              -> 1  (flags exception 2, 3.6)
;   AGI: mov al,[edx] follows mov dh,bh by one slot (mov [edi],al / jne) -> no AGI;
;   mov [edi],al follows dec edi by one slot -> no AGI.
;
; Where it is not exact 24:8 (the reference span emulates these carries; see
; workloads/reference_spans.h):
; - For a negative v step m = 0FFh, and ecx as a whole is (h + 1) * 2^24 + dv: u's
;   fraction gains 1/256 per pixel, and each time v wraps below 0 the 0 byte borrows
;   1/256 from it. Drawn leftwards, a v growing to the right is such a negative step.
; - A positive v step's wraps past 255 collect in the 0 byte; the 256th would reach u.
; - The carry out of u's whole part goes into dh, which mov dh,bh overwrites, unless dh is
;   0FFh (v whole = 255): then it reaches T and the rest of the scanline reads outside the
;   texture (zero in the simulator). Drawn leftwards, a u growing to the right steps by
;   H = 0FFh and carries out of X at almost every pixel, so the texture's last row does it.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 4 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 22.04 +- 0.01
; CHECK: summary.stalls.dcache == 16.16 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.89 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 24.73 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 6.65 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 29.42 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 6.65 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.81 +- 0.01
%include "span_contract.inc"
%include "palmer_packing.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     edi, [span_width]
        mov     esi, [span_dest]        ; E: the left end
        mov     ebp, [du]
        mov     edx, [left_u]           ; (a pair between edi's load and the lea: no AGI)
        lea     ecx, [edi-1]            ; steps from the first pixel to the last
        add     edi, esi                ; D: one past the right end
        mov     eax, ebp
        shr     edx, 8
        imul    eax, ecx
        add     eax, edx                ; u at the last pixel (24:8)
        mov     ebx, [dv]
        imul    ebx, ecx
        mov     edx, [left_v]
        shr     edx, 8
        add     ebx, edx                ; v at the last pixel (24:8)
        neg     ebp                     ; the steps leftwards: -du
        mov     ecx, [dv]
        neg     ecx                     ; and -dv
        PALMER_PACKING
.L:     mov     al, [edx]               ; get pixel
        add     ebx, ecx                ; step v, and u's fraction
        adc     edx, ebp                ; step u's whole part (+carry)
        dec     edi
        mov     dh, bh                  ; v whole into the address
        cmp     edi, esi
        mov     [edi], al               ; plot pixel
        jne     .L
        ret
