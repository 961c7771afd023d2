; fatmap.txt section 9, second loop: u and v interpolated directly in bl/bh, the
; fractional parts in cl/ch, the carry carrying the overflow into the whole parts.
;
; Contract (label .inner): ebx = texture base (64 KiB aligned) with bl = u, bh = v whole
; parts; cl/ch = u/v fractions; dl/dh = du/dv fractions; [du+1]/[dv+1] = du/dv whole
; parts; edi = destination; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 7 clocks per pixel; the seed gives no figure.
;   mov al,[ebx]   | add cl,dl                           -> 1
;   adc bl,[du+1]  | add ch,dh                           -> 2  (ADC is PU, 2.2; reg,mem is
;                                                              2 clocks, 11; two flag
;                                                              writers pair, 3.5)
;   adc bh,[dv+1]  | mov [edi],al                        -> 2
;   inc edi        | dec ebp                             -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: bh is written three slots before the next mov al,[ebx].
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     ebx, TEXTURE + 0x2010   ; v = 32, u = 16
        mov     edi, SCREEN
        mov     ebp, 0x10000
        mov     cl, 0x00                ; u fraction
        mov     ch, 0x80                ; v fraction
        mov     dl, [du]                ; du fraction
        mov     dh, [dv]                ; dv fraction
.inner: mov     al, [ebx]               ; get pixel from the aligned texture
        add     cl, dl                  ; update fractional part of u
        adc     bl, [du+1]              ; + whole part of du (+carry)
        add     ch, dh                  ; update fractional part of v
        adc     bh, [dv+1]              ; + whole part of dv (+carry)
        mov     [edi], al               ; plot pixel
        inc     edi
        dec     ebp
        jnz     .inner
        ret

du:     dd      0xC0                    ; du = 0.75 (24:8)
dv:     dd      0x40                    ; dv = 0.25 (24:8)
