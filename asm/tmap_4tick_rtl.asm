; fatmap.txt section 9, fourth loop: the 5-tick loop drawn right to left, so that the
; destination index esi doubles as the loop counter. Seed: "The loop should now run at 4
; clock ticks."
;
; The seed prints the fifth instruction as `adc dh, ah`; the whole part of v lives in bh
; (the texel address is ebx), so it must be `adc bh, ah` as in the 5-tick loop: with dh
; the v coordinate would never advance. This file uses bh.
;
; REFERENCE: 24.8
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws one 320-pixel
; scanline for `p5sim analyze`). Drawing from the right end, u and v start at the last
; pixel and step by -du, -dv: the same 24:8 values as the left-to-right loops, in the
; other order. Inner loop registers (label .inner): ebx = texture base, bl = u and bh = v
; whole parts; ecx = u (24:8), ebp = -du (24:8); dh = v fraction, dl = -dv fraction,
; ah = -dv whole part; edi = destination - 1, esi = pixels left (> 0): pixel i at [edi+i].
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   add ecx,ebp    | mov al,[ebx]                        -> 1
;   mov bl,ch      | add dh,dl                           -> 1
;   adc bh,ah      | mov [edi+esi],al                    -> 1
;   dec esi        | jnz .inner                          -> 1  (a flag writer pairs with
;                                                              a Jcc reading it, 3.6)
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 4 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 21.78 +- 0.01
; CHECK: summary.stalls.dcache == 15.89 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.89 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 21.99 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 6.65 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 26.65 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 6.65 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.79 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     esi, [span_width]
        mov     edi, [span_dest]
        dec     edi
        lea     eax, [esi-1]            ; steps from the first pixel to the last
        mov     ecx, [du]
        imul    ecx, eax
        mov     edx, [left_u]
        shr     edx, 8
        add     ecx, edx                ; u at the last pixel (24:8)
        mov     ebp, [du]
        neg     ebp                     ; -du
        mov     edx, [dv]
        imul    edx, eax
        mov     eax, [left_v]
        shr     eax, 8
        add     edx, eax                ; v at the last pixel (24:8)
        mov     ebx, [texture]
        mov     bh, dh                  ; v whole part
        mov     dh, dl                  ; v fraction
        mov     eax, [dv]
        neg     eax                     ; -dv: al = fraction, ah = whole part
        mov     dl, al
        mov     bl, ch                  ; u whole part
.inner: add     ecx, ebp                ; update u
        mov     al, [ebx]               ; get pixel
        mov     bl, ch
        add     dh, dl                  ; update fractional part of v
        adc     bh, ah                  ; + whole part of dv (the seed's typo: dh)
        mov     [edi+esi], al           ; plot pixel
        dec     esi
        jnz     .inner
        ret
