; Displacement + immediate (P5-TIMING 3.10): a store with both never pairs on the P54C.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
start:  mov ecx, 1000
        mov edi, 0x510000
top:    mov dword [edi], 0      ; no displacement: pairs
        mov dword [edi+4], 0    ; displacement and immediate: NP
        add edi, 8
        dec ecx
        jnz top
        ret
