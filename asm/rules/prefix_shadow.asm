; Prefix shadowing (P5-TIMING 7.2, 15.8): a 2-clock pair hides a prefix decode clock in
; the next two slots only. Here ADD AX is the third slot after it: the 66h costs a clock.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 8
; CHECK: summary.stalls.multi_cycle == 2
; CHECK: summary.stalls.prefix == 1
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510000
top:    add edx, [esi]          ; 2 clocks
        add esi, 4
        inc ebx
        inc ebp
        add ebx, 3
        add ebp, 5
        add ax, [edi]           ; 66h
        dec ecx
        jnz top
        ret
