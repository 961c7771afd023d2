; Consecutive branches (P5-TIMING 8.6): a loop that is a single pair. While the pipeline
; is flushed after a misprediction, the next pair's branch is predicted not taken
; whatever its entry; here that branch is the loop branch itself, every iteration.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
; CHECK: summary.stalls.branch_mispredict == 4
start:  mov ecx, 1000
top:    dec ecx
        jnz top
        ret
