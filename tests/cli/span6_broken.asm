; The six-tick loop with a deliberate error, which the pixel check must catch.
%include "../../asm/span_contract.inc"
span:   mov     ecx, [left_u]           ; current u (16:16)
        mov     edx, [left_v]           ; current v (16:16)
        shr     ecx, 8                  ; make them 24:8
        shr     edx, 8
        mov     ebx, [texture]
        mov     bl, ch                  ; make ebx point to the first texel
        mov     bh, dh
        mov     esi, [du]
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: add     edx, [dv]               ; update v
        add     ecx, esi                ; update u
        inc     ecx                     ; a deliberate error: u drifts
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        mov     [edi], al               ; plot pixel
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        ret
