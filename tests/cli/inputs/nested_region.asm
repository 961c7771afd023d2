; nested loops: 10 rows of 100 pixels, the inner loop marked as the region to measure
start:  mov     edi, 0x600000
        mov     edx, 10
.row:   mov     ecx, 100
; P5SIM-BEGIN pixels
.px:    mov     [edi], al
        inc     edi
        dec     ecx
        jnz     .px
; P5SIM-END
        add     edi, 220
        dec     edx
        jnz     .row
        ret
