; Pair classes (P5-TIMING 2.3, 1.9): the NP instruction first; the branch is now V.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
start:  mov ecx, 1000
top:    not edx
        add ebx, eax
        add esi, 4
        dec ecx
        jnz top
        ret
