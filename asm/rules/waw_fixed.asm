; WAW (P5-TIMING 3.2, 5.1): the upper bytes are cleared once, before the loop; the byte
; loads then pair with each other.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510004
        xor eax, eax
        xor ebx, ebx
top:    mov al, [esi]
        mov bl, [edi]
        add edx, eax
        add ebp, ebx
        inc esi
        inc edi
        dec ecx
        jnz top
        ret
