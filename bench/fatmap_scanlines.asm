; The fatmap section 9 six-tick inner loop drawing `scanlines` scanlines of 320 pixels
; across a 64 KiB-aligned texture: the workload of the execution-speed benchmark.
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     ebx, TEXTURE
.line:  mov     edi, SCREEN
        mov     ebp, 320
        mov     ecx, 0x1000             ; u = 16.0 (24:8)
        mov     edx, 0x2000             ; v = 32.0 (24:8)
        mov     esi, 0xC0               ; du = 0.75
        mov     bl, ch
        mov     bh, dh
.inner: add     edx, [dv]
        add     ecx, esi
        mov     al, [ebx]
        mov     bl, ch
        mov     [edi], al
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        dec     dword [scanlines]
        jnz     .line
        ret

dv:        dd   0x40
scanlines: dd   10000
