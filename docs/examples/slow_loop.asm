; The failing check of docs/ci.md: fatmap's six-tick loop after a change that put a
; multiply into it. The expectations are the loop's own; the multiply breaks them.
; RUN: analyze --iterations 100
; CHECK: summary.ticks_per_iteration == 6 +- 0
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000
DV      equ 0x00610000

start:  mov     dword [DV], 0x40        ; dv = 0.25 (24:8)
        mov     ebx, TEXTURE
        mov     edi, SCREEN
        mov     ebp, 320
        mov     ecx, 0x1000             ; u = 16.0 (24:8)
        mov     edx, 0x2000             ; v = 32.0 (24:8)
        mov     esi, 0xC0               ; du = 0.75
.inner: add     edx, [DV]
        add     ecx, esi
        mov     al, [ebx]
        mov     bl, ch
        mov     [edi], al
        imul    eax, eax                ; the change under review
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        ret
