start:  mov     esi, 0x12340000
        mov     eax, [esi]
        ret
