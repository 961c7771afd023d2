; Pair classes (P5-TIMING 2.2): a shift by an immediate is PU, it pairs only as the
; U member. Here it comes second, so ADD runs alone.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
start:  mov ecx, 1000
top:    add edx, ebp
        shl eax, 1              ; PU: refused as V
        dec ecx
        jnz top
        ret
