; Prefixes (P5-TIMING 3.11, 7.1): a 16-bit operation carries 66h: one decode clock in
; which nothing pairs, then the instruction goes to U only.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 6
; CHECK: summary.stalls.prefix == 2
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510000
top:    mov ax, [esi]           ; 66h
        mov [edi], ax           ; 66h
        add esi, 2
        add edi, 2
        dec ecx
        jnz top
        ret
