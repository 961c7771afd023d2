; Imperfect pairing (P5-TIMING 4.1, 4.2): two read/modify/write instructions pair in
; 5 clocks, two more than either alone.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 7
; CHECK: summary.stalls.imperfect_pair == 2
; CHECK: summary.stalls.multi_cycle == 2
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510004        ; another cache bank (4.4)
top:    add [esi], eax          ; 3 clocks
        add [edi], ebx          ; 3 clocks
        add esi, 4
        add edi, 4
        dec ecx
        jnz top
        ret
