start:  mov     eax, ebx
        add     eax, 1
        ret
other:  mov     eax, 7
        ret
