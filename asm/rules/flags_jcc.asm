; Flag exception 2 (P5-TIMING 3.6, 2.4): LOOP is NP and takes several clocks (11).
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 7
; CHECK: summary.stalls.multi_cycle == 5
start:  mov ecx, 1000
        mov esi, 0x500000
top:    add eax, [esi]
        add esi, 4
        loop top
        ret
