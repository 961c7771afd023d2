; RAW (P5-TIMING 3.1): the V instruction may not read a register the U instruction
; writes. Each step here needs the one before it.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510000
top:    mov eax, [esi]
        add eax, ebx            ; reads eax
        mov [edi], eax          ; reads eax
        add esi, 4
        add edi, 4
        dec ecx
        jnz top
        ret
