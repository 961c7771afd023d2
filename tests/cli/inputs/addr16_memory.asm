; a 67h prefix with a memory operand: 16-bit addressing
start:  db      0x67, 0x8b, 0x07         ; mov eax, [bx]
        ret
