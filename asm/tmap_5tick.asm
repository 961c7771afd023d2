; fatmap.txt section 9, third loop: u in a 32-bit register (ecx), v by the carry method in
; dh/bh. No memory variables, so it cannot be unrolled to write a word or dword at a time.
; Seed: "this version should run at 5 ticks per pixel."
;
; Contract (label .inner): ebx = texture base (64 KiB aligned), bl = u and bh = v whole
; parts; ecx = u (24:8), esi = du (24:8); dh = v fraction, dl = dv fraction, ah = dv
; whole part; edi = destination; ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 5 clocks per pixel; the seed agrees.
;   add ecx,esi    | mov al,[ebx]                        -> 1
;   mov bl,ch      | add dh,dl                           -> 1  (ecx written by the pair
;                                                              before: no contention)
;   adc bh,ah      | mov [edi],al                        -> 1  (ADC is PU, 2.2; it writes
;                                                              bh, mov reads al and edi)
;   inc edi        | dec ebp                             -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: ebx is last written by adc bh,ah two slots before the next mov al,[ebx].
; RUN: analyze --iterations 200
TEXTURE equ 0x00500000
SCREEN  equ 0x00600000

start:  mov     ebx, TEXTURE
        mov     edi, SCREEN
        mov     ebp, 0x10000
        mov     ecx, 0x1000             ; u = 16.0 (24:8)
        mov     esi, 0xC0               ; du = 0.75
        mov     dl, 0x40                ; dv fraction = 0.25
        mov     dh, 0x80                ; v fraction = 0.5
        mov     ah, 0                   ; dv whole part
        mov     bh, 32                  ; v whole part
        mov     bl, ch
.inner: add     ecx, esi                ; update u
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        add     dh, dl                  ; update fractional part of v
        adc     bh, ah                  ; + whole part of dv (+carry)
        mov     [edi], al               ; plot pixel
        inc     edi
        dec     ebp
        jnz     .inner
        ret
