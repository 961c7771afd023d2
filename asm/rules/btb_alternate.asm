; 2-bit counter (P5-TIMING 8.2, 8.3): a branch taken every other time. The entry goes
; 3 -> 2 -> 3: it always predicts taken, and every not-taken run mispredicts (4 clocks,
; the JZ is in V: 8.11).
; RUN: analyze --iterations 20 --warmup 4 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5.5
; CHECK: summary.stalls.branch_mispredict == 2
start:  mov ecx, 1000
        xor eax, eax
top:    inc eax
        test al, 1
        jz skip
        add edx, ebx            ; odd counts only
skip:   dec ecx
        jnz top
        ret
