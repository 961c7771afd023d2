; Pair classes (P5-TIMING 2.4, 5.2): MOVZX is NP and carries a 0Fh prefix (7.1).
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 6
; CHECK: summary.stalls.multi_cycle == 2
; CHECK: summary.stalls.prefix == 1
start:  mov ecx, 1000
        mov esi, 0x500000
top:    movzx eax, byte [esi]   ; NP, 3 clocks + 1 prefix clock
        inc esi
        add edx, eax
        dec ecx
        jnz top
        ret
