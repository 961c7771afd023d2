; AGI (P5-TIMING 6.1): an address register written in the previous clock delays the
; instruction (and its pair) by one clock.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
; CHECK: summary.stalls.agi == 1
start:  mov ecx, 1000
        mov esi, 0x500000
top:    add esi, 4
        add edx, eax
        mov eax, [esi]          ; esi written in the previous clock
        dec ecx
        jnz top
        ret
