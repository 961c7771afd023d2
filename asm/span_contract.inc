; The span contract of `p5sim render`: before each scanline the harness stores these
; variables and calls the file's `span` routine, which draws the scanline and returns.
; Everything a loop needs per scanline comes from here; registers are free for it.
;
;   [span_dest]   address of the first pixel (frame buffer + y * WIDTH + x; WIDTH is
;                 320 unless `render --size` sets another)
;   [span_width]  pixels to draw, > 0
;   [left_u]      u of the first pixel, 16:16        [left_v]   v, 16:16
;   [dudx]        du per pixel, 16:16                [dvdx]     dv per pixel, 16:16
;   [du]          du per pixel, 24:8 (dudx >> 8)     [dv]       dv per pixel, 24:8
;   [texture]     texture base, 256x256 bytes, aligned on 64 KiB
;   [span_y]      the scanline's row from 0: a loop may draw odd rows right to left
;                 (section 20's alternating direction) as long as every pixel gets the
;                 texel it gets left to right
;
; For the perspective loops (a `perspective-...` reference) also, in single precision:
;   [left_w]      1/z at the first pixel's top-left corner
;   [left_uw]     u/z there (u in texels)                 [left_vw]  v/z
;   [dwdx]        1/z per pixel    [duwdx]  u/z per pixel  [dvwdx]    v/z per pixel
; The x87 is as the loop left it at its previous scanline (FNINIT's state before the
; first): a loop leaves its stack empty.
;
; A file may also define a `triangle` routine: the harness calls it once before each
; triangle's scanlines, with [dudx], [dvdx], [du], [dv] set for the triangle and
;   [table]         where per-triangle tables go (section 13)
;   [table_length]  the longest scanline's width, rounded up, plus one
; Its cycles are reported apart from the scanlines'. (asm/span_contract.h is this contract
; in C, with the variables of a triangle routine in C, asm/triangle.c, besides.)
;
; The first line of the form `; REFERENCE: NAME` names the C++ span whose arithmetic the
; loop must reproduce pixel for pixel (workloads/reference_spans.h): 24.8 (the default),
; 16.16, lookup, palmer-rtl, palmer-ltr, tiled, perspective-fdiv, perspective-16,
; perspective-8 or perspective-4-magic (workloads/perspective.h). For `tiled` the harness
; stores the texture in section 20's 8x4-texel tiles (asm/tiled_texture.inc) instead of
; row by row; the loop steps u and v in 16:16, and its frame is the 16.16 loop's.
;
; Memory map: code and data at 0x00400000 (up to these variables), these variables at
; 0x004E0000, texture at 0x00500000, frame buffer at 0x00600000 (WIDTH x HEIGHT bytes, at
; most 1 MiB), tables at 0x00700000, stack below 0x00800000.
TEXTURE_BASE    equ 0x00500000
FRAME_BASE      equ 0x00600000
SPAN_VARS       equ 0x004E0000
span_dest       equ SPAN_VARS + 0
span_width      equ SPAN_VARS + 4
left_u          equ SPAN_VARS + 8
left_v          equ SPAN_VARS + 12
dudx            equ SPAN_VARS + 16
dvdx            equ SPAN_VARS + 20
du              equ SPAN_VARS + 24
dv              equ SPAN_VARS + 28
texture         equ SPAN_VARS + 32
table           equ SPAN_VARS + 36
table_length    equ SPAN_VARS + 40
span_y          equ SPAN_VARS + 44
left_w          equ SPAN_VARS + 48
left_uw         equ SPAN_VARS + 52
left_vw         equ SPAN_VARS + 56
dwdx            equ SPAN_VARS + 60
duwdx           equ SPAN_VARS + 64
dvwdx           equ SPAN_VARS + 68

; The `start` of a loop file: the variables of one 320-pixel scanline from u = 16,
; v = 32.5 with du = 0.75, dv = 0.25 per pixel, for `p5sim analyze` and `p5sim run`.
%macro ONE_SCANLINE 0
        mov     dword [span_dest], FRAME_BASE
        mov     dword [span_width], 320
        mov     dword [left_u], 0x00100000
        mov     dword [left_v], 0x00208000
        mov     dword [dudx], 0x0000C000
        mov     dword [dvdx], 0x00004000
        mov     dword [du], 0xC0
        mov     dword [dv], 0x40
        mov     dword [texture], TEXTURE_BASE
        mov     dword [table], 0x00700000
        mov     dword [table_length], 321
%endmacro

; The same for a perspective loop: 1/z = 0.5 all along, u/z from 64 in steps of 0.32, v/z
; 64: u from 128 texels in steps of 0.64, v 128.
%macro ONE_PERSPECTIVE_SCANLINE 0
        ONE_SCANLINE
        mov     dword [left_w], 0x3F000000      ; 0.5
        mov     dword [left_uw], 0x42800000     ; 64.0
        mov     dword [left_vw], 0x42800000     ; 64.0
        mov     dword [dwdx], 0
        mov     dword [duwdx], 0x3EA3D70A       ; 0.32
        mov     dword [dvwdx], 0
%endmacro
