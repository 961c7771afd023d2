; Flag exception 1 (P5-TIMING 3.5): two flag writers may pair, but only the flags are
; excepted: a sum in one register is a chain of RAWs.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
; CHECK: summary.stalls.multi_cycle == 2
start:  mov ecx, 1000
        mov esi, 0x500000
top:    add eax, [esi]
        add eax, [esi+4]        ; reads eax: RAW
        add esi, 8
        dec ecx
        jnz top
        ret
