start:  inc     eax
        jmp     start
