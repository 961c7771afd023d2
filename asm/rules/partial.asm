; Partial registers (P5-TIMING 3.4): BL and BH are both EBX for RAW/WAW. fatmap's
; 6-tick loop with its instructions in the order one would first write them.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 8
; CHECK: summary.stalls.agi == 1
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ebp, 1000
        mov ebx, 0x520000       ; texture base, bl/bh = u/v
        mov edi, 0x510000
        mov esi, 0x180          ; du
        mov dword [0x500000], 0x40  ; dv
top:    add edx, [0x500000]     ; v += dv
        add ecx, esi            ; u += du
        mov bl, ch
        mov bh, dh              ; bl and bh are both ebx
        mov al, [ebx]
        mov [edi], al
        inc edi
        dec ebp
        jnz top
        ret
