; REFERENCE: perspective-16
; Perspective-correct mapping as the games after fatmap did it: one FDIV per 16 pixels, u
; and v interpolated linearly (16:16) in between, and the divide for the next segment's
; end started before the current segment's pixels, so that it runs while they are drawn.
; The span sets single precision and rounding toward zero once (FLDCW), which makes the
; divide 19 clocks and FISTP a truncation, and puts the control word back at its end. The
; last segment may be shorter: its steps come from IDIV by its length instead of a shift.
; Each segment starts exactly at the previous one's end, so the linear error never adds up.
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline 8 times for `p5sim analyze` and `p5sim run` (an
; iteration is one 16-pixel segment).
;
; Prediction, all data in L1 (P5-TIMING.md), per 16-pixel segment: 222.4 clocks, 13.9 a
; pixel; with one segment in 20 also carrying the scanline's start and end (below), 242.3
; an iteration of `analyze`.
;   16 pixels of the 16:16 loop, 9 clocks each (asm/tmap_16_16.asm's derivation: 7 slots,
;   an AGI, ADD reg,mem 2 clocks), and 2 clocks of bank conflicts (a texel read in the
;   bank of the [dv_seg] read it pairs with, 4.3)                       -> 146
;   the segment's work, 76: its two ends converted (FLD, FMUL, FMUL, FISTP twice: FISTP 6
;   clocks, 12.7, and 16 clocks waiting for the products, 12.1 and 12.6), the next end
;   stepped (FILD, then FLD, FMUL, FADDP three times: each FADDP waits for its FMUL, 12.1),
;   FLD1 2 clocks and the FDIV's issue clock, the integer bookkeeping (about 20 slots and
;   one AGI), two CALLs and their RETs (RET 2 clocks), and 4.5 clocks of mispredicted
;   segment branches (8.11).
;   The FDIV itself is hidden: it needs 19 clocks at single precision (12.3, 12.13) and
;   the 144 clocks of pixels run under it (integer instructions overlap it after its
;   first clock, 12.3), so no FP instruction ever waits for the FP unit (fp_busy 0). Only
;   at the span's start are the divides exposed: the first two, with nothing to hide
;   behind, cost 2 x 19 plus their conversions; with the two FLDCWs (8 clocks each, 12.7)
;   and the rest of a scanline's start and end its first segment takes about 620 clocks.
;   On the mesh's scanlines of one or two pixels that is most of the cost (120 clocks a
;   pixel there, against 21 on the floor).
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then the floor and the mesh with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 242.34 +- 0.01
; CHECK: summary.stalls.fp_busy == 0 +- 0
; CHECK: summary.stalls.fp_operand == 19.37 +- 0.01
; CHECK: summary.stalls.agi == 16.89 +- 0.01
; CHECK: summary.stalls.bank == 1.87 +- 0.01
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 21.10 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.039 +- 0.001
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 119.78 +- 0.01
%include "span_contract.inc"

start:  ONE_PERSPECTIVE_SCANLINE
        mov     dword [scanlines], 8    ; 160 segments: enough iterations for `analyze`
.again: call    span
        dec     dword [scanlines]
        jnz     .again
        ret

span:   fnstcw  [saved_cw]
        fldcw   [single_chop]
        mov     edi, [span_dest]
        mov     ecx, [span_width]
        mov     [left], ecx
        fld     dword [left_vw]
        fld     dword [left_uw]
        fld     dword [left_w]          ; w uw vw
        fld1
        fdiv    st0, st1                ; z w uw vw, at the first pixel: nothing hides it
        call    convert
        mov     esi, [u_end]            ; u, v of the segment's first pixel, 16:16
        mov     edx, [v_end]
        mov     eax, 16
        cmp     ecx, eax
        jae     .first
        mov     eax, ecx
.first: mov     [seg_len], eax
        call    step                    ; w, u/z, v/z at the first segment's end
        fld1
        fdiv    st0, st1
        call    convert                 ; its u and v: the first divide is exposed too
.segment:                               ; esi, edx: the segment's first u, v; [seg_len] pixels
        mov     eax, [u_end]
        mov     ebx, [v_end]
        sub     eax, esi
        sub     ebx, edx
        mov     ecx, [seg_len]
        cmp     ecx, 16
        jne     .short
        sar     eax, 4
        sar     ebx, 4
        jmp     .steps
.short: mov     [dv_seg], edx           ; IDIV takes EDX: keep v
        cdq
        idiv    ecx
        mov     ebp, eax                ; du
        mov     eax, ebx
        cdq
        idiv    ecx
        mov     ebx, eax                ; dv
        mov     eax, ebp
        mov     edx, [dv_seg]
.steps: mov     ebp, eax                ; du
        mov     [dv_seg], ebx
        mov     eax, [left]
        sub     eax, ecx
        mov     [left], eax             ; pixels after this segment
        jz      .pixels
        cmp     eax, 16
        jbe     .next
        mov     eax, 16
.next:  mov     [next_len], eax
        fild    dword [next_len]
        call    step_by
        fld1
        fdiv    st0, st1                ; the next segment's end: runs under the pixels
.pixels:
        mov     ebx, edx
        mov     eax, esi
        shr     ebx, 8
        shr     eax, 16
        and     ebx, 0xFF00
        and     eax, 0xFF
        add     esi, ebp
        add     edx, [dv_seg]
        mov     al, [ebx+eax+TEXTURE_BASE]
        mov     [edi], al
        inc     edi
        dec     ecx
        jnz     .pixels
        mov     esi, [u_end]            ; the next segment starts at this one's end
        mov     edx, [v_end]
        cmp     dword [left], 0
        je      .done
        call    convert                 ; waits for what is left of the divide
        mov     eax, [next_len]
        mov     [seg_len], eax
        jmp     .segment
.done:  fstp    st0
        fstp    st0
        fstp    st0
        fldcw   [saved_cw]
        ret

; z w uw vw -> w uw vw: [u_end] = (z * u/z) * 65536 and [v_end] likewise, truncated.
convert:
        fld     st0
        fmul    st0, st3
        fmul    dword [f65536]
        fistp   dword [u_end]
        fmul    st0, st3
        fmul    dword [f65536]
        fistp   dword [v_end]
        ret

; w uw vw -> the same [seg_len] pixels on.
step:   fild    dword [seg_len]
; n w uw vw -> w + n dw, uw + n duw, vw + n dvw.
step_by:
        fld     dword [dwdx]
        fmul    st0, st1
        faddp   st2, st0
        fld     dword [duwdx]
        fmul    st0, st1
        faddp   st3, st0
        fld     dword [dvwdx]
        fmul    st0, st1
        faddp   st4, st0
        fstp    st0
        ret

; The variables the span writes lie in lines of their own: a write into a line of the
; code cache would invalidate it (10.5).
align 32
f65536:      dd 65536.0
single_chop: dw 0x0C7F
saved_cw:    dw 0
left:        dd 0
seg_len:     dd 0
next_len:    dd 0
dv_seg:      dd 0
scanlines:   dd 0
u_end:       dd 0
v_end:       dd 0
