; REFERENCE: lookup
; Section 13's table-lookup loop as a render span, with its table builder as the
; per-triangle routine.
%include "../../asm/span_contract.inc"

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
        add     edx, 4                  ; ebx holds table[0] = 0; edx points at table[1]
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
