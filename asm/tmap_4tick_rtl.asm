; fatmap.txt section 9, fourth loop: the 5-tick loop drawn right to left, so that the
; destination index esi doubles as the loop counter. Seed: "The loop should now run at 4
; clock ticks."
;
; The seed prints the fifth instruction as `adc dh, ah`; the whole part of v lives in bh
; (the texel address is ebx), so it must be `adc bh, ah` as in the 5-tick loop: with dh
; the v coordinate would never advance. This file uses bh.
;
; Contract (label .inner): ebx = texture base (64 KiB aligned), bl = u and bh = v whole
; parts; ecx = u (24:8), ebp = du (24:8); dh = v fraction, dl = dv fraction, ah = dv
; whole part; edi = destination base, esi = pixels left (> 0): pixel i goes to [edi+i].
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   add ecx,ebp    | mov al,[ebx]                        -> 1
;   mov bl,ch      | add dh,dl                           -> 1
;   adc bh,ah      | mov [edi+esi],al                    -> 1
;   dec esi        | jnz .inner                          -> 1  (a flag writer pairs with
;                                                              a Jcc reading it, 3.6)
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     ebx, TEXTURE
        mov     edi, SCREEN
        mov     esi, 0x10000
        mov     ecx, 0x1000             ; u = 16.0 (24:8)
        mov     ebp, 0xC0               ; du = 0.75
        mov     dl, 0x40                ; dv fraction = 0.25
        mov     dh, 0x80                ; v fraction = 0.5
        mov     ah, 0                   ; dv whole part
        mov     bh, 32                  ; v whole part
        mov     bl, ch
.inner: add     ecx, ebp                ; update u
        mov     al, [ebx]               ; get pixel
        mov     bl, ch
        add     dh, dl                  ; update fractional part of v
        adc     bh, ah                  ; + whole part of dv (the seed's typo: dh)
        mov     [edi+esi], al           ; plot pixel
        dec     esi
        jnz     .inner
        ret
