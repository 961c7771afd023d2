; fatmap.txt section 9, first traditional inner loop: u and v interpolated in two 32-bit
; registers (ecx, edx) as 24:8 fixed point; "should run at 6 ticks per pixel" (seed).
;
; Register contract of the inner loop (label .inner):
;   ebx = texture base, 64 KiB aligned; bl/bh = u/v whole parts of the current texel
;   ecx = u (24:8), edx = v (24:8), esi = du (24:8), [dv] = dv (24:8)
;   edi = first destination pixel, ebp = pixels to draw (> 0)
;
; This file is a self-contained demonstration: it builds a 256x256 XOR texture, draws one
; 320-pixel scanline across it and returns the sum of the drawn pixels in eax.

TEXTURE equ 0x00500000          ; aligned on 64 KiB: the loop forms texel addresses in bl/bh
SCREEN  equ 0x00600000
WIDTH   equ 320

start:
        mov     edi, TEXTURE
        xor     ecx, ecx
.fill:  mov     eax, ecx                ; cl = u, ch = v
        xor     al, ah                  ; texel = u xor v
        mov     [edi+ecx], al
        inc     ecx
        cmp     ecx, 0x10000
        jne     .fill

        mov     ebx, TEXTURE
        mov     edi, SCREEN
        mov     ebp, WIDTH
        mov     ecx, [left_u]           ; current u (16:16)
        mov     edx, [left_v]           ; current v (16:16)
        shr     ecx, 8                  ; make them 24:8
        shr     edx, 8
        mov     bl, ch                  ; make ebx point to the first texel
        mov     bh, dh
        mov     esi, [du]
.inner: add     edx, [dv]               ; update v
        add     ecx, esi                ; update u
        mov     al, [ebx]               ; get pixel from the aligned texture
        mov     bl, ch
        mov     [edi], al               ; plot pixel
        mov     bh, dh
        inc     edi
        dec     ebp
        jnz     .inner

        mov     esi, SCREEN             ; checksum of the scanline
        mov     ecx, WIDTH
        xor     eax, eax
        xor     edx, edx
.sum:   mov     dl, [esi]
        add     eax, edx
        inc     esi
        dec     ecx
        jnz     .sum
        ret

left_u: dd      0x00100000              ; u = 16.0
left_v: dd      0x00200000              ; v = 32.0
du:     dd      0x000000C0              ; du = 0.75 per pixel (24:8)
dv:     dd      0x00000040              ; dv = 0.25 per pixel (24:8)
