start:  mov     eax, [0x00100000]
        ret
