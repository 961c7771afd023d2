; Pair classes (P5-TIMING 2.2): the shift first, so it is the U member of a pair.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 2
start:  mov ecx, 1000
top:    shl eax, 1              ; PU in U
        add edx, ebp
        dec ecx
        jnz top
        ret
