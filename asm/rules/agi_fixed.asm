; AGI (P5-TIMING 6.1, 3.3): load first, then advance the pointer in the same pair (a WAR).
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
; CHECK: summary.stalls.agi == 0
start:  mov ecx, 1000
        mov esi, 0x500000
top:    mov eax, [esi]
        add esi, 4
        add edx, eax
        dec ecx
        jnz top
        ret
