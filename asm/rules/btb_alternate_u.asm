; Mispredict penalties (P5-TIMING 8.11): btb_alternate.asm with its JZ in U, where a
; misprediction costs 3 clocks, not 4. LEA counts without writing the flags, so it
; pairs with TEST and JZ goes to U; the pattern is the same.
; RUN: analyze --iterations 20 --warmup 4 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
; CHECK: summary.stalls.branch_mispredict == 1.5
start:  mov ecx, 1000
        xor eax, eax
top:    test al, 1
        lea eax, [eax+1]
        jz skip                 ; U
        add edx, ebx
skip:   dec ecx
        jnz top
        ret
