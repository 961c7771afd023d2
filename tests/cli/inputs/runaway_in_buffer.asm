; fills 8 MiB with zeros, then jumps into it: 00 00 is add [eax], al
start:  mov     edi, 0x10000000
        mov     ecx, 0x200000
        xor     eax, eax
        rep stosd
        mov     eax, 0x10000000
        jmp     eax
