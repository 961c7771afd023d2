; pushes 128 KiB: beyond the 64 KiB stack, then returns
start:  mov     ecx, 0x8000
again:  push    ecx
        dec     ecx
        jnz     again
        add     esp, 0x20000
        ret
