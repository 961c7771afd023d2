; fatmap.txt section 9, third loop: u in a 32-bit register (ecx), v by the carry method in
; dh/bh. No memory variables, so it cannot be unrolled to write a word or dword at a time.
; Seed: "this version should run at 5 ticks per pixel."
;
; REFERENCE: 24.8
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws one 320-pixel
; scanline for `p5sim analyze`). Inner loop registers (label .inner): ebx = texture base,
; bl = u and bh = v whole parts; ecx = u (24:8), esi = du (24:8); dh = v fraction, dl = dv
; fraction, ah = dv whole part; edi = destination; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 5 clocks per pixel; the seed agrees.
;   add ecx,esi    | mov al,[ebx]                        -> 1
;   mov bl,ch      | add dh,dl                           -> 1  (ecx written by the pair
;                                                              before: no contention)
;   adc bh,ah      | mov [edi],al                        -> 1  (ADC is PU, 2.2; it writes
;                                                              bh, mov reads al and edi)
;   inc edi        | dec ebp                             -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: ebx is last written by adc bh,ah two slots before the next mov al,[ebx].
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 5 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 21.79 +- 0.01
; CHECK: summary.stalls.dcache == 15.62 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.17 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 11.29 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.01 +- 0.01
; CHECK: workload.stalls_per_pixel.btb_misapplied == 0.76 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 15.65 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.82 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.01 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     ebx, [texture]
        mov     ecx, [left_u]
        shr     ecx, 8                  ; make it 24:8
        mov     esi, [du]
        mov     dl, [dv]                ; fractional part of delta v
        mov     dh, [left_v+1]          ; fractional part of current v
        mov     ah, [dv+1]              ; whole part of delta v
        mov     bh, [left_v+2]          ; whole part of current v
        mov     bl, ch
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: add     ecx, esi                ; update u
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        add     dh, dl                  ; update fractional part of v
        adc     bh, ah                  ; + whole part of delta v (+carry)
        mov     [edi], al               ; plot pixel
        inc     edi
        dec     ebp
        jnz     .inner
        ret
