; REFERENCE: perspective-fdiv
; Perspective-correct mapping the straightforward way: one FDIV per pixel. 1/z, u/z and v/z
; are linear on the screen (the contract gives them at the first pixel and per pixel), so
; the loop keeps them on the x87 stack, steps them with three FADDs, and divides for z at
; every pixel: u = u/z * z, v = v/z * z. FISTP rounds to the nearest integer (the control
; word is FNINIT's), so the loop subtracts a half first: the integer is then the texel the
; point lies in, as fatmap samples. The baseline of the perspective family: what a divide
; per pixel costs.
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline for `p5sim analyze` and `p5sim run`.
;
; Prediction, all data in L1 (P5-TIMING.md): 80 clocks per pixel, 20 issue slots and 60
; clocks of waiting, nearly all of it for the divide. FP instructions issue alone in U
; unless an FXCH follows (12.5).
;   fld1                      2 clocks (12.7)                           -> 2
;   fdiv st(3)                issues; z after 39 clocks at 64-bit precision (12.3)  -> 1
;   fld st(0)                 waits for z: 38 (12.1)                    -> 39
;   fmul st(3)                                                          -> 1
;   fsub [half]               waits 2 for the product (latency 3, 12.1) -> 3
;   fistp [texel_u]           waits 3 (its value a clock early, 12.6), 6 clocks (12.7) -> 9
;   fmul st(1) | fsub [half]  alone, the second waits 2                 -> 4
;   fistp [texel_v]           as the first                              -> 9
;   fadd | fxch, three times; fxch st(1) alone                          -> 4
;   mov eax,[texel_v] | mov ebx,[texel_u]; and | and; shl | inc; mov al,bl alone
;   (it writes AL and the next reads EAX: 3.4); AGI on EAX (6.1), then the load;
;   mov [edi-1],al | dec ebp; jnz alone in U (a jump pairs only as V, 2.3) -> 8
; The stall counts: fp_operand 38 + 2 + 3 + 2 + 3 = 48, multi_cycle 1 + 5 + 5 = 11
; (clocks past the first of FLD1 and the two FISTPs), AGI 1.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system, then rendering the floor.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 80 +- 0
; CHECK: summary.stalls.fp_operand == 48 +- 0
; CHECK: summary.stalls.multi_cycle == 11 +- 0
; CHECK: summary.stalls.agi == 1 +- 0
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 80.47 +- 0.01
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 84.57 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.031 +- 0.001
%include "span_contract.inc"

start:  ONE_PERSPECTIVE_SCANLINE
        call    span
        ret

span:   mov     edi, [span_dest]
        mov     ebp, [span_width]
        fld     dword [left_w]          ; w
        fld     dword [left_uw]         ; uw w
        fld     dword [left_vw]         ; vw uw w
.pixel: fld1                            ; 1 vw uw w
        fdiv    st0, st3                ; z vw uw w
        fld     st0                     ; z z vw uw w
        fmul    st0, st3                ; u z vw uw w
        fsub    dword [half]
        fistp   dword [texel_u]         ; z vw uw w
        fmul    st0, st1                ; v vw uw w
        fsub    dword [half]
        fistp   dword [texel_v]         ; vw uw w
        fadd    dword [dvwdx]           ; vw' uw w
        fxch    st1                     ; uw vw' w
        fadd    dword [duwdx]           ; uw' vw' w
        fxch    st2                     ; w vw' uw'
        fadd    dword [dwdx]            ; w' vw' uw'
        fxch    st2                     ; uw' vw' w'
        fxch    st1                     ; vw' uw' w'
        mov     eax, [texel_v]
        mov     ebx, [texel_u]
        and     eax, 0xFF
        and     ebx, 0xFF
        shl     eax, 8
        inc     edi
        mov     al, bl
        mov     al, [eax+TEXTURE_BASE]
        mov     [edi-1], al
        dec     ebp
        jnz     .pixel
        fstp    st0
        fstp    st0
        fstp    st0
        ret

align 4
half:    dd 0.5
texel_u: dd 0
texel_v: dd 0
