; REFERENCE: 16.16
; A traditional inner loop keeping u and v in 16:16, for the accuracy comparison with the
; 8-bit-fraction loops of fatmap.txt section 9 (whose 24:8 deltas drop the low 8 bits of
; dudx and dvdx: the seed's "shaky textures"). It forms the texel offset from the whole
; parts each pixel, so it is slower.
;
; Contract: asm/span_contract.inc; `span` draws one scanline, `start` draws a 320-pixel
; scanline for `p5sim analyze` and `p5sim run`.
;
; Prediction, all data in L1 (P5-TIMING.md): 9 clocks per pixel.
;   mov ebx,edx     | mov eax,ecx                        -> 1
;   shr ebx,8 alone: the next shift is U-only too (2.2)  -> 1
;   shr eax,16      | and ebx,0xff00                     -> 1
;   and eax,0xff    | add ecx,esi                        -> 1
;   AGI: the next pair addresses with eax, written in the clock before (6.1) -> 1
;   add edx,[dvdx]  | mov al,[ebx+eax+TEXTURE_BASE]      -> 2  (reg,mem is 2 clocks, 4.2)
;   mov [edi],al    | inc edi                            -> 1
;   dec ebp         | jnz .inner                         -> 1  (3.6)
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 9.133333333333333 +- 0
; CHECK: summary.stalls.agi == 1 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; CHECK: summary.stalls.bank == 0.13 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 21.76 +- 0.01
; CHECK: summary.stalls.dcache == 12.62 +- 0.01
; CHECK: summary.stalls.agi == 1 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.20 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 1.39 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 17.78 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.58 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.38 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    span
        ret

span:   mov     ecx, [left_u]
        mov     edx, [left_v]
        mov     esi, [dudx]
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: mov     ebx, edx
        mov     eax, ecx
        shr     ebx, 8
        shr     eax, 16
        and     ebx, 0xFF00             ; v's whole part * 256
        and     eax, 0xFF               ; u's whole part
        add     ecx, esi                ; update u
        add     edx, [dvdx]             ; update v
        mov     al, [ebx+eax+TEXTURE_BASE]
        mov     [edi], al
        inc     edi
        dec     ebp
        jnz     .inner
        ret
