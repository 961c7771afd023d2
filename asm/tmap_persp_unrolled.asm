; REFERENCE: perspective-16-unrolled
; The perspective family's fastest loop here, for the floor and the mesh alike: one FDIV
; per 16 pixels as asm/tmap_persp16.asm, the pixels unrolled at 4 clocks each, the span's
; first two divides made one, no IDIV, and no FLDCW on a scanline that needs none.
;
;   - Pixels: u and v in 16:16 by the carry method (the seed's section 9), both fractions
;     in the high halves of 32-bit registers so that their carries feed ADC into the whole
;     parts in bl and bh: ebx is the texel's address, the texture aligned on 64 KiB. A
;     segment's 16 pixels are unrolled, so no counter and no branch; a shorter segment
;     jumps into the unrolled code (an entry per length). Each segment reads its first
;     and last pixel's bytes first, so that its writes hit the data cache instead of
;     queueing in the write buffers (9.4), as tmap_cache_warm does per scanline.
;   - A segment of n pixels takes its end p pixels on, n rounded up to a power of two, so
;     that its steps are the ends' difference shifted right by log2 p: no IDIV (46 clocks,
;     twice, in persp16's last segment). Only a span's last segment has p > n; its end
;     then lies up to n - 1 pixels past the span, on the same plane.
;   - The span's start needs 1/w at its first pixel and at its first segment's end: one
;     FDIV gives both, r = 65536 / (w0 * w1), 65536/w0 = r * w1 and 65536/w1 = r * w0. A
;     span of one pixel divides once for that pixel alone.
;   - Every reciprocal is 65536 / w, so a conversion to 16:16 is one FMUL and a FISTP.
;   - The control word (24-bit precision, toward zero: FDIV 19 clocks, FISTP truncates) is
;     set when it is not already, and left so: FNSTCW and a compare (3 clocks) instead of
;     persp16's FLDCW pair (16).
;
; Contract: asm/span_contract.inc (the perspective variables); `span` draws one scanline,
; `start` draws a 320-pixel scanline 8 times for `p5sim analyze` and `p5sim run` (an
; iteration is one 16-pixel segment). What it computes: perspective_unrolled_texels in
; workloads/perspective.h.
;
; Prediction, all data in L1 (P5-TIMING.md), per 16-pixel segment: 118 clocks, 7.4 a
; pixel, half of persp16's 13.9.
;   16 pixels: mov al,[ebx] | add esi,ebp; adc bl,dl | add edx,ecx; adc bh,dh | mov
;   [edi+k],al, ADC in U only (2.2), then an AGI: the next pixel's load uses ebx, which
;   adc bh,dh wrote in the clock before (6.1); the last pixel's AGI clock is the next
;   instruction's                                                        -> 63
;   the end's conversion: FLD, FMUL | FXCH, FMUL | FXCH (an FMUL waits a clock after
;   another, 12.2, and FISTP a clock for its product, 12.1), two FISTPs of 6 clocks with
;   nothing overlapping them (12.7, 12.11)                              -> 17
;   the pixel registers: 24 integer instructions, the shifts in U only (3.3), the two
;   cache-warming reads, the segment's length and the pixels left (SUB m,r 3 clocks)  -> 20
;   the next end: three FLD, FMUL from memory and three FADDP (FP instructions pair only
;   with FXCH, 12.5), FLD and the FDIV's issue clock                    -> 11
;   its log2, the flag for the last segment, the end's copy to the next start, the jump
;   back                                                                 -> 7
;   The FDIV is hidden: its 19 clocks run under the 63 of the pixels (integer instructions
;   overlap it after its first clock, 12.3); the conversion after the pixels never waits
;   for it (fp_busy 0). At a span's start the one divide is exposed: 17 of its clocks
;   have only the span's bookkeeping to hide behind. A call for a span of two pixels takes
;   126 clocks (persp16: 296), one of one pixel 56.
; analyze's iteration, one segment in 20 also carrying the scanline's start and end,
; averages 132.4.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then the floor and the mesh with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 132.39 +- 0.01
; CHECK: summary.stalls.fp_busy == 0 +- 0
; CHECK: summary.stalls.agi == 15.94 +- 0.01
; RUN: render --scene floor
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.53 +- 0.01
; CHECK: workload.perspective_texel_error_mean == 0.038 +- 0.001
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 47.58 +- 0.01
%include "span_contract.inc"

%assign SEGMENT 16
%assign SEGMENT_SHIFT 4

start:  ONE_PERSPECTIVE_SCANLINE
        mov     dword [scanlines], 8    ; enough segments for `analyze`
.again: call    span
        dec     dword [scanlines]
        jnz     .again
        ret

;; The pixel registers from a segment's ends [u0], [v0], [u1], [v1]: its steps are their
;; difference shifted right by %1 (log2 of where its end is).
%macro PIXEL_SETUP 1
        mov     esi, [u0]
        mov     eax, [u1]
        mov     edx, [v0]
        mov     ebp, [v1]
        sub     eax, esi
        sub     ebp, edx
        sar     eax, %1                 ; du, 16:16
        mov     ebx, TEXTURE_BASE
        sar     ebp, %1                 ; dv
        mov     bl, [u0+2]              ; u's whole part
        shl     esi, 16                 ; u's fraction in the high half
        mov     bh, [v0+2]              ; v's: ebx = the first texel's address
        shl     edx, 16                 ; v's fraction in the high half
        mov     [seg_du], eax
        mov     [seg_dv], ebp
        mov     ecx, ebp
        mov     ebp, eax
        mov     al, [edi]               ; the segment's pixels into the data cache (9.4)
        shl     ebp, 16                 ; du's fraction in the high half
        mov     dl, [seg_du+2]          ; du's whole part
        shl     ecx, 16                 ; dv's fraction in the high half
        mov     dh, [seg_dv+2]          ; dv's whole part
        mov     al, [edi+SEGMENT-1]
%endmacro

span:   fnstcw  [cw_now]
        mov     eax, [cw_now]
        mov     edi, [span_dest]
        cmp     eax, SPAN_CONTROL
        je      .cw_set
        fldcw   [span_control]
.cw_set:
        mov     ecx, [span_width]
        mov     eax, SEGMENT
        cmp     ecx, 1
        je      .pixel
        cmp     ecx, eax
        jae     .whole
        mov     eax, ecx                ; the first segment's pixels, n = min(16, width)
.whole: fld     dword [dwdx]
        fmul    dword [ends+eax*4]      ; p*dw: p = n rounded up to a power of two
        fld     dword [duwdx]
        fmul    dword [ends+eax*4]      ; p*duw p*dw
        fld     dword [dvwdx]
        fmul    dword [ends+eax*4]      ; p*dvw p*duw p*dw
        fxch    st2                     ; p*dw p*duw p*dvw
        fadd    dword [left_w]          ; w1 p*duw p*dvw: the first segment's end
        fld     dword [left_w]          ; w0 w1 p*duw p*dvw
        fmul    st0, st1                ; P w1 p*duw p*dvw: P = w0 * w1
        fxch    st2                     ; p*duw w1 P p*dvw
        fadd    dword [left_uw]         ; U1 w1 P p*dvw
        fxch    st3                     ; p*dvw w1 P U1
        fadd    dword [left_vw]         ; V1 w1 P U1
        fld     dword [f65536]
        fdivrp  st3, st0                ; V1 w1 r U1: r = 65536 / P, exposed
        sub     ecx, eax
        mov     [left], ecx             ; the pixels after the first segment
        mov     [len], eax
        mov     ecx, [shifts+eax*4]
        mov     [shift], ecx
        fld     st2                     ; r V1 w1 r U1
        fmul    st0, st2                ; z0 V1 w1 r U1: 65536 / w0 = r * w1
        fxch    st3                     ; r V1 w1 z0 U1
        fmul    dword [left_w]          ; z1 V1 w1 z0 U1: 65536 / w1 = r * w0
        fxch    st3                     ; z0 V1 w1 z1 U1
        fld     st0
        fmul    dword [left_uw]         ; a z0 V1 w1 z1 U1: a = z0 * u/z
        fxch    st1
        fmul    dword [left_vw]         ; b a V1 w1 z1 U1: b = z0 * v/z
        fld     st4
        fmul    st0, st6                ; c b a V1 w1 z1 U1: c = z1 * U1
        fxch    st5
        fmul    st0, st3                ; d b a V1 w1 c U1: d = z1 * V1
        fxch    st2                     ; a b d V1 w1 c U1
        fistp   dword [u0]              ; the span's first u and v, 16:16
        fistp   dword [v0]              ; d V1 w1 c U1
        fxch    st3
        fistp   dword [u1]              ; V1 w1 d U1: the first segment's end
        fxch    st3
        fxch    st2                     ; d w1 U1 V1
        fistp   dword [v1]              ; w1 U1 V1
        jmp     .converted

; One pixel: only its texel, from 65536 / w0.
.pixel: fld     dword [f65536]
        fdiv    dword [left_w]
        fld     st0
        fmul    dword [left_uw]
        fxch    st1
        fmul    dword [left_vw]
        fxch    st1
        fistp   dword [u0]
        fistp   dword [v0]
        mov     ebx, TEXTURE_BASE
        mov     bl, [u0+2]
        mov     bh, [v0+2]
        mov     al, [ebx]
        mov     [edi], al
        ret

; z w U V: w, u/z, v/z at the segment's end p pixels on, z = 65536 / w; [u0], [v0] its
; start (16:16), [len] its pixels, [shift] log2 p, [left] the pixels after it.
.segment:
        fld     st0
        fmul    st0, st3                ; z*U z w U V
        fxch    st1
        fmul    st0, st4                ; z*V z*U w U V
        fxch    st1
        fistp   dword [u1]              ; the segment's end, 16:16
        fistp   dword [v1]              ; w U V
.converted:
        mov     eax, [left]
        test    eax, eax
        jz      .last
        PIXEL_SETUP SEGMENT_SHIFT       ; a whole segment, then n = min(16, left)
        mov     eax, [left]
        cmp     eax, SEGMENT
        jbe     .next
        mov     eax, SEGMENT
.next:  sub     [left], eax
        mov     [len], eax
        fld     dword [dwdx]            ; the next segment's end: w U V
        fmul    dword [ends+eax*4]      ; p*dw w U V
        fld     dword [duwdx]
        fmul    dword [ends+eax*4]
        fld     dword [dvwdx]
        fmul    dword [ends+eax*4]      ; p*dvw p*duw p*dw w U V
        fxch    st2
        faddp   st3, st0
        faddp   st3, st0
        faddp   st3, st0                ; w' U' V'
        fld     dword [f65536]
        fdiv    st0, st1                ; z w' U' V': runs under the pixels
        mov     eax, [shifts+eax*4]
        mov     [shift], eax
        xor     eax, eax                ; ah = 0: more segments follow
%assign k 0
%rep SEGMENT
.px %+ k:
        mov     al, [ebx]
        add     esi, ebp                ; u's fraction; CF into its whole part
        adc     bl, dl
        add     edx, ecx                ; v's fraction
        adc     bh, dh
        mov     [edi+k], al
%assign k k+1
%endrep
        test    ah, ah
        jnz     .done
        mov     eax, [u1]               ; the next segment starts at this one's end
        mov     ecx, [v1]
        mov     [u0], eax
        mov     [v0], ecx
        add     edi, SEGMENT
        jmp     .segment
.last:  mov     ecx, [shift]
        PIXEL_SETUP cl
        mov     eax, [len]              ; 1 to 16 pixels: the last of the blocks
        lea     edi, [edi+eax-SEGMENT]
        or      eax, 0x100              ; ah = 1: the span's last segment
        jmp     [entries-0x400+eax*4]
.done:  fstp    st0
        fucompp
        ret

; The variables the span writes lie in lines of their own: a write into a line of the
; code cache would invalidate it (10.5).
align 32
f65536:         dd 65536.0
; Per segment length n, 1 to 16: where its end is, n rounded up to a power of two p (a
; float), and log2 p, the shift that makes its steps.
ends:           dd 0.0, 1.0, 2.0, 4.0, 4.0, 8.0, 8.0, 8.0, 8.0
                dd 16.0, 16.0, 16.0, 16.0, 16.0, 16.0, 16.0, 16.0
shifts:         dd 0, 0, 1, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4
; The unrolled code's entry for a segment of n pixels: its last n blocks.
entries:        dd 0
%assign n 1
%rep SEGMENT
%assign block SEGMENT - n
                dd span.px %+ block
%assign n n+1
%endrep
SPAN_CONTROL    equ 0x0C7F              ; 24-bit precision, toward zero, all masked
span_control:   dw SPAN_CONTROL
align 32
cw_now:         dd 0                    ; FNSTCW writes its low word
left:           dd 0
len:            dd 0
shift:          dd 0
u0:             dd 0
v0:             dd 0
u1:             dd 0
v1:             dd 0
seg_du:         dd 0
seg_dv:         dd 0
scanlines:      dd 0
