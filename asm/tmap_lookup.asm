; fatmap.txt section 13: the table-lookup inner loop. Each pixel's texel offset comes from
; a precalculated table of dwords (built by tmap_mklookup.asm), so the texture needs no
; alignment. Seed: "should be 4 clock ticks per pixel on a Pentium".
;
; Contract (label .inner): esi = texture base + the scanline's start texel, ebx = offset
; of the current texel, edx = pointer to the next table entry, edi = destination,
; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   mov al,[esi+ebx] | mov ebx,[edx]                     -> 1  (WAR on ebx allowed, 3.3)
;   mov [edi],al     | add edx,4                         -> 1
;   inc edi          | dec ebp                           -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: ebx and edx are written two slots before their next use as addresses.
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000
TABLE   equ 0x00700000

start:  mov     esi, TEXTURE + 0x2010
        mov     edx, TABLE
        mov     edi, SCREEN
        mov     ebp, 0x10000
        xor     ebx, ebx
.inner: mov     al, [esi+ebx]           ; get pixel
        mov     ebx, [edx]              ; get offset for next pixel
        mov     [edi], al               ; plot pixel
        add     edx, 4
        inc     edi
        dec     ebp
        jnz     .inner
        ret
