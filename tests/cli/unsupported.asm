start:  mov     eax, 1
        cmove   eax, ebx        ; P6 instruction
        ret
