; A block (no backward branch): repeated back to back by analyze.
start:  mov     eax, [esi]
        add     ebx, eax
        ret
