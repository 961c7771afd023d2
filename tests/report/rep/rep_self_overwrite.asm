; rep stosb writing NOPs over itself and the NOPs after it: the first pass runs the REP
; to the end (it runs from the instruction decoded first), later passes run the NOPs
start:  cld
        mov     edi, fill
        mov     ecx, 8
        mov     al, 0x90
fill:   rep     stosb
        times 6 nop
        ret
