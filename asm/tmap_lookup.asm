; fatmap.txt section 13: the table-lookup inner loop. Each pixel's texel offset comes from
; a precalculated table of dwords (built by tmap_mklookup.asm), so the texture needs no
; alignment. Seed: "should be 4 clock ticks per pixel on a Pentium".
;
; REFERENCE: lookup
; Contract: asm/span_contract.inc. `triangle` builds the table of texel offsets once per
; triangle (section 13's builder, as in tmap_mklookup.asm); `span` draws a scanline from
; it; `start` builds a table and draws one 320-pixel scanline for `p5sim analyze`.
; The seed's setup leaves ebx unset; here ebx starts as table[0] = 0 and edx points at
; table[1], so that pixel i reads offset table[i]. The texture needs no alignment; the
; scanline starts at its first pixel's whole u and v (section 14's distortion).
; Inner loop registers (label .inner): esi = texture base + the scanline's start texel,
; ebx = offset of the current texel, edx = pointer to the next table entry,
; edi = destination, ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   mov al,[esi+ebx] | mov ebx,[edx]                     -> 1  (WAR on ebx allowed, 3.3)
;   mov [edi],al     | add edx,4                         -> 1
;   inc edi          | dec ebp                           -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: ebx and edx are written two slots before their next use as addresses.
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    triangle
        call    span
        ret

triangle:
        xor     ebx, ebx                ; u = 0
        xor     ecx, ecx                ; v = 0
        mov     esi, [du]
        mov     edi, [dv]
        mov     edx, [table]
        mov     ebp, [table_length]
.mklookup:
        mov     eax, ecx
        add     ecx, edi                ; update v
        mov     al, bh
        add     ebx, esi                ; update u
        mov     [edx], eax              ; table[i] = u + 256 * v
        add     edx, 4
        dec     ebp
        jnz     .mklookup
        ret

span:   mov     esi, [texture]
        xor     eax, eax
        mov     al, [left_u+2]          ; whole parts of the first pixel's u and v
        mov     ah, [left_v+2]
        add     esi, eax
        mov     edx, [table]
        add     edx, 4
        xor     ebx, ebx
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: mov     al, [esi+ebx]           ; get pixel
        mov     ebx, [edx]              ; get offset for next pixel
        mov     [edi], al               ; plot pixel
        add     edx, 4
        inc     edi
        dec     ebp
        jnz     .inner
        ret
