; Prefix shadowing (P5-TIMING 7.2, 15.8): the same instructions, the 2-clock pair just
; before ADD AX: its second clock hides the 66h decode clock.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 7
; CHECK: summary.stalls.multi_cycle == 2
; CHECK: summary.stalls.prefix == 0
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510000
top:    inc ebx
        inc ebp
        add ebx, 3
        add ebp, 5
        add edx, [esi]          ; 2 clocks
        add esi, 4
        add ax, [edi]           ; 66h, decoded during the pair before
        dec ecx
        jnz top
        ret
