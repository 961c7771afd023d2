; fatmap.txt section 9, first traditional inner loop: u and v in two 32-bit registers.
; Seed: "This loop should run at 6 ticks per pixel."
; REFERENCE: 24.8
;
; Contract: asm/span_contract.inc. `span` sets up the registers from the scanline's
; variables and draws it; `start` draws one 320-pixel scanline (for `p5sim analyze`).
; Inner loop registers (label .inner): ebx = texture base with bl/bh = u/v of the current
; texel; ecx = u, edx = v (24:8); esi = du (24:8); [dv] = dv (24:8); edi = destination;
; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 6 clocks per pixel.
;   add edx,[dv] (2 clocks, read/modify) | add ecx,esi   -> 2  (4.2: row r/m, column reg)
;   mov al,[ebx]    | mov bl,ch                          -> 1  (WAR on ebx is allowed, 3.3)
;   mov [edi],al    | mov bh,dh                          -> 1
;   inc edi         | dec ebp                            -> 1
;   jnz .inner alone in U (the pair before it is full)   -> 1  (1.9, 2.3)
; No AGI: ebx is written two slots before the next mov al,[ebx]. The seed agrees.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 6 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 21.53 +- 0.01
; CHECK: summary.stalls.dcache == 15.07 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 11.90 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.01 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 1.39 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 15.83 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.68 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.01 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     ecx, [left_u]           ; current u
        mov     edx, [left_v]           ; current v
        shr     ecx, 8                  ; make them 24:8
        shr     edx, 8
        mov     ebx, [texture]
        mov     bl, ch                  ; make ebx point to the first texel
        mov     bh, dh
        mov     esi, [du]
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: add     edx, [dv]               ; update v
        add     ecx, esi                ; update u
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        mov     [edi], al               ; plot pixel
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        ret
