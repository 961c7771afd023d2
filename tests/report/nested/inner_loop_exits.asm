; Nested loops whose inner loop exits on every pass: its branch leaves BTB state 3 at the
; exit and goes back to it on the next pass, and the pass's first slots issue from other
; carried states than the inner loop's steady ones. The steady trace of the inner loop is
; walked again on every pass; every figure must be the one computed slot by slot.
start:  mov     ebp, 60
.pass:  mov     esi, table
        mov     ecx, 5
.inner: mov     eax, [esi]
        add     eax, ebx
        mov     [esi+64], eax           ; a write miss: no write-allocate
        add     esi, 4
        dec     ecx
        jnz     .inner
        inc     ebx
        dec     ebp
        jnz     .pass
        ret

align 32
table:  times 32 dd 7
