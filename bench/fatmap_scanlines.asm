; The fatmap section 9 six-tick inner loop drawing 10,000 scanlines of 320 pixels across
; a 64 KiB-aligned texture: the workload of the execution-speed benchmark. The variables
; live on their own page: writes next to code would make Unicorn (QEMU) retranslate.
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000
DV      equ 0x00610000
LINES   equ 0x00610004

start:  mov     dword [DV], 0x40        ; dv = 0.25 (24:8)
        mov     dword [LINES], 10000
        mov     ebx, TEXTURE
.line:  mov     edi, SCREEN
        mov     ebp, 320
        mov     ecx, 0x1000             ; u = 16.0 (24:8)
        mov     edx, 0x2000             ; v = 32.0 (24:8)
        mov     esi, 0xC0               ; du = 0.75
        mov     bl, ch
        mov     bh, dh
.inner: add     edx, [DV]
        add     ecx, esi
        mov     al, [ebx]
        mov     bl, ch
        mov     [edi], al
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        dec     dword [LINES]
        jnz     .line
        ret
