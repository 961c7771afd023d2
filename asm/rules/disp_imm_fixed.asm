; Displacement + immediate (P5-TIMING 3.10): the constant in a register, loaded once.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
start:  mov ecx, 1000
        mov edi, 0x510000
        xor eax, eax
top:    mov [edi], eax
        mov [edi+4], eax
        add edi, 8
        dec ecx
        jnz top
        ret
