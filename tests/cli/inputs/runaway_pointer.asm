; a runaway pointer: writes one dword per 4 KiB page, forever
start:  mov     eax, 0x10000000
again:  mov     [eax], eax
        add     eax, 4096
        jmp     again
