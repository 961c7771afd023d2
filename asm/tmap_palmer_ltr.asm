; fatmap.txt section 9: Sean L. Palmer's loop drawn left to right, esi counting the
; pixels (the author's variant). Registers as in tmap_palmer_rtl.asm, except edi = the
; destination before the first pixel and esi = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel, as fast as the
; right-to-left original; the seed gives no figure.
;   mov al,[edx]   | add ebx,ecx                         -> 1
;   adc edx,ebp    | inc edi                             -> 1  (ADC is PU, 2.2)
;   mov dh,bh      | dec esi                             -> 1
;   mov [edi],al   | jnz .inner                          -> 1  (flags exception 2, 3.6)
; No AGI: edi is written two slots before mov [edi],al, edx two slots before the next
; mov al,[edx].
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     edx, TEXTURE + 0x2010   ; v = 32, u = 16
        mov     ebx, 0x00002080
        mov     ecx, 0xC0000040
        mov     ebp, 0
        mov     edi, SCREEN - 1
        mov     esi, 0x10000
        mov     dh, bh
.inner: mov     al, [edx]
        add     ebx, ecx
        adc     edx, ebp
        inc     edi
        mov     dh, bh
        dec     esi
        mov     [edi], al
        jnz     .inner
        ret
