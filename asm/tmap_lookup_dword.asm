; fatmap.txt section 13: the table-lookup loop unrolled to four pixels written as one
; dword. Seed: "9 (8 if we assume that shl and rol are pairable in the U pipeline) ticks
; per 4 pixel".
;
; Contract (label .inner): esi = texture base + start texel, ebx/ecx = offsets of the
; next two texels, edx = pointer to the next table entries, edi = destination - 4,
; ebp = dwords left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 8 clocks per 4 pixels (2 per pixel), not
; the seed's 9. The seed counts both SHL and ROL as unpairable; SHL by an immediate pairs
; in U (2.2), ROL by an immediate other than 1 does not pair at all (2.4, 15.3: Agner
; measured it; AP-500's table says PU).
;   mov al,[esi+ebx] | mov ebx,[edx]                     -> 1  (WAR on ebx allowed, 3.3)
;   mov ah,[esi+ecx] | mov ecx,[edx+4]                   -> 1
;   shl eax,16       | add edi,4                         -> 1
;   mov al,[esi+ebx] | mov ebx,[edx+8]                   -> 1
;   mov ah,[esi+ecx] | mov ecx,[edx+12]                  -> 1
;   rol eax,16 alone (NP)                                -> 1
;   add edx,16       | mov [edi],eax                     -> 1
;   dec ebp          | jnz .inner                        -> 1  (flags exception 2, 3.6)
; No AGI: every address register is written at least two slots before its use.
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000
TABLE   equ 0x00700000

start:  mov     esi, TEXTURE + 0x2010
        mov     edx, TABLE
        mov     edi, SCREEN - 4
        mov     ebp, 0x10000
        xor     ebx, ebx
        xor     ecx, ecx
.inner: mov     al, [esi+ebx]           ; get pixel #1
        mov     ebx, [edx]
        mov     ah, [esi+ecx]           ; get pixel #2
        mov     ecx, [edx+4]
        shl     eax, 16                 ; move pixels 1 and 2 to the high word
        add     edi, 4
        mov     al, [esi+ebx]           ; get pixel #3
        mov     ebx, [edx+8]
        mov     ah, [esi+ecx]           ; get pixel #4
        mov     ecx, [edx+12]
        rol     eax, 16                 ; swap the high and low words
        add     edx, 16
        mov     [edi], eax              ; plot all 4 pixels
        dec     ebp
        jnz     .inner
        ret
