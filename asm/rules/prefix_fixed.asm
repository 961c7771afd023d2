; Prefixes (P5-TIMING 7.1): two words at a time as one dword, no prefix.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
; CHECK: summary.stalls.prefix == 0
start:  mov ecx, 500
        mov esi, 0x500000
        mov edi, 0x510000
top:    mov eax, [esi]
        add esi, 4
        mov [edi], eax
        add edi, 4
        dec ecx
        jnz top
        ret
