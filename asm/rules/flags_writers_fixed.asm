; Flag exception 1 (P5-TIMING 3.5): two sums, added together after the loop. Every pair
; in the loop is two flag writers; the flags after a pair are the V member's.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ecx, 1000
        mov esi, 0x500000
top:    add eax, [esi]
        add edx, [esi+4]
        add esi, 8
        dec ecx
        jnz top
        add eax, edx
        ret
