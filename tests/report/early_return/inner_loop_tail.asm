; The run returns inside an iteration: an iteration is one pass of .outer (its jmp), and
; the last pass runs its inner loop and leaves before the jmp. Its slots repeat the steady
; ones, so counting them in bulk would fold them into the steady figures.
start:  mov     ecx, 40
.outer: mov     esi, 16
.inner: add     edx, [value]            ; 2 clocks: a multi-cycle stall per pass
        dec     esi
        jnz     .inner
        dec     ecx
        jz      .done
        jmp     .outer
.done:  ret

align 32
value:  dd 3
