; RAW (P5-TIMING 3.1): independent pointer updates between the dependent steps.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510000
top:    mov eax, [esi]
        add edi, 4
        add eax, ebx
        add esi, 4
        mov [edi-4], eax        ; edi advanced two clocks ago: no AGI (6.2)
        dec ecx
        jnz top
        ret
