; Imperfect pairing (P5-TIMING 4.2, 5.1): load, add and store as 1-clock pairs.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
; CHECK: summary.stalls.imperfect_pair == 0
; CHECK: summary.stalls.multi_cycle == 0
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510004        ; another cache bank (4.4)
top:    mov edx, [esi]
        mov ebp, [edi]
        add edx, eax
        add ebp, ebx
        mov [esi], edx
        mov [edi], ebp
        add esi, 4
        add edi, 4
        dec ecx
        jnz top
        ret
