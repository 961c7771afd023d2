; Partial registers (P5-TIMING 3.4, 3.3): fatmap's order: each byte write of EBX pairs
; with an instruction that does not touch EBX; MOV AL,[EBX] / MOV BL,CH is a WAR.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 6
; CHECK: summary.stalls.agi == 0
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ebp, 1000
        mov ebx, 0x520000
        mov edi, 0x510000
        mov esi, 0x180
        mov dword [0x500000], 0x40
top:    add edx, [0x500000]
        add ecx, esi
        mov al, [ebx]
        mov bl, ch
        mov [edi], al
        mov bh, dh
        inc edi
        dec ebp
        jnz top
        ret
