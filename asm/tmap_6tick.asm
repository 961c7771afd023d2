; fatmap.txt section 9, first traditional inner loop: u and v in two 32-bit registers.
; Seed: "This loop should run at 6 ticks per pixel."
;
; Contract (label .inner): ebx = texture base, 64 KiB aligned, bl/bh = u/v of the current
; texel; ecx = u, edx = v (24:8); esi = du (24:8); [dv] = dv (24:8); edi = destination;
; ebp = pixels left (> 0). Draws ebp pixels left to right.
;
; Prediction, all data in L1 (P5-TIMING.md): 6 clocks per pixel.
;   add edx,[dv] (2 clocks, read/modify) | add ecx,esi   -> 2  (4.2: row r/m, column reg)
;   mov al,[ebx]    | mov bl,ch                          -> 1  (WAR on ebx is allowed, 3.3)
;   mov [edi],al    | mov bh,dh                          -> 1
;   inc edi         | dec ebp                            -> 1
;   jnz .inner alone in U (the pair before it is full)   -> 1  (1.9, 2.3)
; No AGI: ebx is written two slots before the next mov al,[ebx]. The seed agrees.
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     ebx, TEXTURE
        mov     edi, SCREEN
        mov     ebp, 0x10000
        mov     ecx, 0x1000             ; u = 16.0
        mov     edx, 0x2000             ; v = 32.0
        mov     esi, 0xC0               ; du = 0.75
        mov     bl, ch
        mov     bh, dh
.inner: add     edx, [dv]               ; update v
        add     ecx, esi                ; update u
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        mov     [edi], al               ; plot pixel
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner
        ret

dv:     dd      0x40                    ; dv = 0.25
