; The NASM twin of docs/examples/loop.s: the same bytes, so the same figures.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 3 +- 0.01
start:  mov     ebx, 0x500000
        mov     edi, 0x600000
        mov     ecx, 100
.l:     mov     al, [ebx]
        add     edx, ebp
        mov     [edi], al
        inc     edi
        dec     ecx
        jnz     .l
        ret
