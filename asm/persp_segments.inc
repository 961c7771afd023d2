; The span routine of the perspective loops that divide once per SEGMENT_PIXELS pixels
; (asm/tmap_persp16.asm, asm/tmap_persp8.asm), and their `start`, as two macros that the
; including file expands after its `start:` and `span:` labels. It sets SEGMENT_PIXELS (a
; power of two) and SEGMENT_SHIFT (its log2), defines MAGIC_CONVERSION for the
; magic-number conversion (below), and includes span_contract.inc first. What it computes:
; perspective_segment_texels in workloads/perspective.h.
;
; One FDIV per segment, u and v interpolated linearly (16:16) in between, and the divide
; for the next segment's end started before the current segment's pixels, so that it runs
; while they are drawn. The span sets single precision and rounding toward zero once
; (FLDCW), which makes the divide 19 clocks and FISTP a truncation, and puts the control
; word back at its end. The last segment may be shorter: its steps come from IDIV by its
; length instead of a shift. Each segment starts exactly at the previous one's end, so the
; linear error never adds up.
;
; With MAGIC_CONVERSION (asm/tmap_persp4.asm) the span sets 53-bit precision and rounding
; to nearest instead, and converts u and v to 16:16 by adding 1.5 * 2^36 and storing the
; double (FSTP m64, 2 clocks, against FISTP's 6): its low dword is then u * 65536 rounded
; to the nearest integer (P5-TIMING 12.14). The divide takes 33 clocks at that precision.
%macro PERSPECTIVE_SEGMENTS_START 0
        ONE_PERSPECTIVE_SCANLINE
        mov     dword [scanlines], 8    ; enough segments for `analyze`
.again: call    span
        dec     dword [scanlines]
        jnz     .again
        ret
%endmacro

%macro PERSPECTIVE_SEGMENTS_SPAN 0
        fnstcw  [saved_cw]
        fldcw   [span_control]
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
        mov     eax, SEGMENT_PIXELS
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
        cmp     ecx, SEGMENT_PIXELS
        jne     .short
        sar     eax, SEGMENT_SHIFT
        sar     ebx, SEGMENT_SHIFT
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
        cmp     eax, SEGMENT_PIXELS
        jbe     .next
        mov     eax, SEGMENT_PIXELS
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

; z w uw vw -> w uw vw: [u_end] = (z * u/z) * 65536 and [v_end] likewise, truncated (or,
; by the magic number, rounded).
convert:
        fld     st0
        fmul    st0, st3
%ifdef MAGIC_CONVERSION
        fadd    qword [magic]           ; 1.5 * 2^36: the double's low dword is u in 16:16
        fstp    qword [u_end]
        fmul    st0, st3
        fadd    qword [magic]
        fstp    qword [v_end]
%else
        fmul    dword [f65536]
        fistp   dword [u_end]
        fmul    st0, st3
        fmul    dword [f65536]
        fistp   dword [v_end]
%endif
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
%ifdef MAGIC_CONVERSION
magic:       dq 103079215104.0          ; 1.5 * 2^36
span_control: dw 0x027F                 ; 53-bit precision, to nearest, all masked
%else
f65536:      dd 65536.0
span_control: dw 0x0C7F                 ; 24-bit precision, toward zero, all masked
%endif
saved_cw:    dw 0
left:        dd 0
seg_len:     dd 0
next_len:    dd 0
dv_seg:      dd 0
scanlines:   dd 0
%ifdef MAGIC_CONVERSION
u_end:       dq 0                       ; FSTP writes the double; the loop reads its low dword
v_end:       dq 0
%else
u_end:       dd 0
v_end:       dd 0
%endif
%endmacro
