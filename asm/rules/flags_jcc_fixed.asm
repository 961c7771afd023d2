; Flag exception 2 (P5-TIMING 3.6, 5.1): DEC writes the flags JNZ reads, and the two
; pair all the same.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ecx, 1000
        mov esi, 0x500000
top:    add eax, [esi]
        add esi, 4
        dec ecx
        jnz top
        ret
