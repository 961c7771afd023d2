; The FP benchmark's shape on a small scale: an inner loop of x87 rows over eight vectors,
; run again on every pass, with stores to data beside the code in its page.
start:  mov     ebp, 40
.pass:  mov     esi, vectors
        mov     edi, out
        mov     ecx, 8
.row:   fld     dword [esi]
        fmul    dword [scale]
        fld     dword [esi+4]
        fmul    dword [scale+4]
        fxch    st1
        faddp   st1, st0
        fstp    dword [edi]
        add     esi, 8
        add     edi, 4
        dec     ecx
        jnz     .row
        dec     ebp
        jnz     .pass
        ret

align 16
scale:   dd 1.5, -0.25
vectors: times 8 dd 1.0, -2.0
out:     times 8 dd 0
