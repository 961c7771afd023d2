; rep movsd copying 80-dword lines to successive destination lines: the source stays in
; L1 after the first line, the destination lines miss (no write-allocate)
start:  cld
        mov     ebx, 0x600000
.line:  mov     esi, 0x500000
        mov     edi, ebx
        mov     ecx, 80
        rep     movsd
        add     ebx, 320
        jmp     .line
