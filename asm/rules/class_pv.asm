; Pair classes (P5-TIMING 2.3, 1.9): a branch pairs only as V. Pipes are counted from
; the last instruction that ran alone (NOT, NP): two instructions after it fill a pair,
; so JNZ lands in U and runs alone.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
start:  mov ecx, 1000
top:    add ebx, eax
        not edx                 ; NP: ADD before it runs alone too
        add esi, 4
        dec ecx
        jnz top
        ret
