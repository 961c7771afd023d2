; esi is written in the clock before it addresses memory: 4 clocks a pass, one of them an AGI.
start:  mov     esi, 0x10000
.loop:  add     esi, 4
        mov     eax, [esi]
        dec     ecx
        jnz     .loop
        ret
