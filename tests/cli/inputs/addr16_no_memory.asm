; a 67h prefix on an instruction without a memory operand changes nothing
start:  db      0x67, 0x0d, 1, 0, 0, 0   ; or eax, 1
        ret
