; fatmap.txt section 9, second loop: u and v interpolated directly in bl/bh, the
; fractional parts in cl/ch, the carry carrying the overflow into the whole parts.
;
; REFERENCE: 24.8
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws one 320-pixel
; scanline for `p5sim analyze`). Inner loop registers (label .inner): ebx = texture base
; with bl = u, bh = v whole parts; cl/ch = u/v fractions; dl/dh = du/dv fractions;
; [du+1]/[dv+1] = du/dv whole parts; edi = destination; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 7 clocks per pixel; the seed gives no figure.
;   mov al,[ebx]   | add cl,dl                           -> 1
;   adc bl,[du+1]  | add ch,dh                           -> 2  (ADC is PU, 2.2; reg,mem is
;                                                              2 clocks, 11; two flag
;                                                              writers pair, 3.5)
;   adc bh,[dv+1]  | mov [edi],al                        -> 2
;   inc edi        | dec ebp                             -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: bh is written three slots before the next mov al,[ebx].
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 7.133333333333334 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; CHECK: summary.stalls.bank == 0.13 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 22.07 +- 0.01
; CHECK: summary.stalls.dcache == 14.93 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; CHECK: summary.stalls.bank == 0.13 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 13.08 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 2.39 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.01 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 16.89 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.75 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 2.39 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     ebx, [texture]
        mov     cl, [left_u+1]          ; fractional part of current u
        mov     ch, [left_v+1]          ; fractional part of current v
        mov     dl, [du]                ; fractional part of delta u
        mov     dh, [dv]                ; fractional part of delta v
        mov     bl, [left_u+2]          ; whole part of current u
        mov     bh, [left_v+2]          ; whole part of current v
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: mov     al, [ebx]               ; get pixel from the aligned texture
        add     cl, dl                  ; update fractional part of u
        adc     bl, [du+1]              ; + whole part of du (+carry)
        add     ch, dh                  ; update fractional part of v
        adc     bh, [dv+1]              ; + whole part of dv (+carry)
        mov     [edi], al               ; plot pixel
        inc     edi
        dec     ebp
        jnz     .inner
        ret
