start:  mov     eax, 10
        xor     ecx, ecx
        div     ecx
        ret
