; No entry = not taken (P5-TIMING 8.3): the test inverted, the branch taken 7 in 8; its
; one not-taken run costs a single misprediction (state 3 -> 2 still predicts taken).
; RUN: analyze --iterations 40 --warmup 8 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4.59 +- 0.01
; CHECK: summary.stalls.branch_mispredict == 0.59 +- 0.01
; CHECK: summary.stalls.btb_misapplied == 0
start:  mov ecx, 1000
        xor eax, eax
        jmp top
often:  add edx, ebx
        jmp back
top:    inc eax
        test al, 7
        jnz often               ; taken 7 in 8
        add esi, ebx
back:   dec ecx
        jnz top
        ret
