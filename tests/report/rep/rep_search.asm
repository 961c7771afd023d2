; repne scasb for a byte that is not there, repe cmpsd over two equal strings, and a
; REP with ECX = 0 on every other iteration
start:  cld
        xor     edx, edx
.line:  mov     edi, 0x500000
        mov     ecx, 20
        mov     al, 1
        repne   scasb
        mov     esi, 0x500000
        mov     edi, 0x540000
        mov     ecx, 12
        repe    cmpsd
        mov     ecx, edx
        mov     edi, 0x580000
        rep     stosd
        xor     edx, 5
        jmp     .line
