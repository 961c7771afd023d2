; memcpy of 2 KiB by qwords through two integer registers
start:  mov     esi, 0x500000
        mov     edi, 0x600000
        mov     ecx, 256
.l:     mov     eax, [esi]
        mov     edx, [esi+4]
        mov     [edi], eax
        mov     [edi+4], edx
        add     esi, 8
        add     edi, 8
        dec     ecx
        jnz     .l
        ret
