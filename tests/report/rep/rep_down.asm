; rep movsd with DF set, copying down: ESI - 4 - EDI is a multiple of 32, so every
; iteration meets the REP MOVS bank rule; then rep lodsd forwards
start:  mov     ebx, 0x500104
.line:  std
        mov     esi, ebx
        mov     edi, 0x500100
        mov     ecx, 24
        rep     movsd
        cld
        mov     esi, ebx
        mov     ecx, 6
        rep     lodsd
        add     ebx, 32
        dec     ebp
        jnz     .line
        ret
