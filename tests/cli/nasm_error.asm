start:  mov     eax, 1
        ; the next line is not an instruction
        frobnicate eax
        ret
