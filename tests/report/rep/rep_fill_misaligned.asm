; rep stosd to a misaligned destination, a line of 40 dwords per iteration, then a
; rep stosb tail of 3 bytes
start:  cld
        mov     eax, 0x01010101
        mov     ebx, 0x600001
.line:  mov     edi, ebx
        mov     ecx, 40
        rep     stosd
        mov     ecx, 3
        rep     stosb
        add     ebx, 163
        jmp     .line
