; runs off the end of its code: no ret
start:  mov     eax, 1
        add     eax, 2
