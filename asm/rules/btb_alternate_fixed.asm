; 2-bit counter (P5-TIMING 8.2, 8.3): unrolled by two, the pattern is in the code and the
; inner branch is gone. One iteration here is two of btb_alternate.asm.
; RUN: analyze --iterations 20 --warmup 4 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 2
; CHECK: summary.stalls.branch_mispredict == 0
start:  mov ecx, 500
top:    add edx, ebx
        dec ecx
        jnz top
        ret
