; fatmap.txt section 9: Sean L. Palmer's loop, drawing from the right end of the scanline.
; u and v whole and fractional parts packed so that one add/adc pair steps both:
;   edx = TTYX (texture base, v whole, u whole), ebx = x0Yy (u fraction, v whole, v
;   fraction), ecx = hmVv (du fraction, borrow fix, dv whole, dv fraction), ebp = 000H
;   (du whole); edi = one past the current destination, esi = the end (left) address.
; Seed: "the following 4 tick loop".
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   mov al,[edx]   | add ebx,ecx                         -> 1
;   adc edx,ebp    | dec edi                             -> 1  (ADC is PU, 2.2; flags of
;                                                              dec do not matter to adc)
;   mov dh,bh      | cmp edi,esi                         -> 1
;   mov [edi],al   | jne .L                              -> 1  (flags exception 2, 3.6)
;   AGI: mov al,[edx] follows mov dh,bh by one slot (mov [edi],al / jne) -> no AGI;
;   mov [edi],al follows dec edi by one slot -> no AGI.
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     edx, TEXTURE + 0x2010   ; v = 32, u = 16
        mov     ebx, 0x00002080         ; u frac 0, v = 32, v frac 0.5
        mov     ecx, 0xC0000040         ; du frac 0.75, dv = 0.25
        mov     ebp, 0                  ; du whole part
        mov     edi, SCREEN + 0x10000
        mov     esi, SCREEN
        mov     dh, bh
.L:     mov     al, [edx]
        add     ebx, ecx
        adc     edx, ebp
        dec     edi
        mov     dh, bh
        cmp     edi, esi
        mov     [edi], al
        jne     .L
        ret
