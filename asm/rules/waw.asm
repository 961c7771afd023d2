; WAW (P5-TIMING 3.2, 3.4): two instructions writing the same register do not pair;
; XOR EAX then MOV AL both write EAX.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 6
start:  mov ecx, 1000
        mov esi, 0x500000
        mov edi, 0x510004       ; another cache bank (4.4)
top:    xor eax, eax
        mov al, [esi]           ; writes eax again
        xor ebx, ebx
        mov bl, [edi]           ; writes ebx again
        add edx, eax
        add ebp, ebx
        inc esi
        inc edi
        dec ecx
        jnz top
        ret
