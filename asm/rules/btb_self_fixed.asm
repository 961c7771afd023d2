; Consecutive branches (P5-TIMING 8.6, 8.7): one more pair between the branch and its
; target; the loop now takes more instructions and fewer clocks.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 2
; CHECK: summary.stalls.branch_mispredict == 0
start:  mov ecx, 1000
top:    nop
        nop
        dec ecx
        jnz top
        ret
