; No entry = not taken (P5-TIMING 8.3, 8.9): a branch taken once in eight. Each taken
; run finds no entry, and the new entry, made in state 3, then mispredicts twice more.
; The rare path sits before the loop so that JNZ TOP stays the last backward branch.
; RUN: analyze --iterations 40 --warmup 8 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 6.75
; CHECK: summary.stalls.branch_mispredict == 2.38 +- 0.01
; CHECK: summary.stalls.btb_misapplied == 0.38 +- 0.01
start:  mov ecx, 1000
        xor eax, eax
        jmp top
rare:   add esi, ebx
        jmp back
top:    inc eax
        test al, 7
        jz rare                 ; taken 1 in 8
        add edx, ebx
back:   dec ecx
        jnz top
        ret
