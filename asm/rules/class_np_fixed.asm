; Pair classes (P5-TIMING 5.1, 5.2): XOR once before the loop, then a pairable byte MOV.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
; CHECK: summary.stalls.multi_cycle == 0
; CHECK: summary.stalls.prefix == 0
start:  mov ecx, 1000
        mov esi, 0x500000
        xor eax, eax            ; upper 24 bits stay zero
top:    mov al, [esi]
        inc esi
        add edx, eax
        dec ecx
        jnz top
        ret
