; fatmap.txt section 13: the loop that builds the lookup table of texel offsets,
; lookup[i] = (u >> 8) + (v & ~0xFF) with u, v stepped by du, dv (24:8).
;
; Contract (label .mklookup): ebx = ecx = 0 (u, v); esi = du, edi = dv (24:8);
; edx = table pointer; ebp = entries (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per entry; the seed gives no figure.
;   mov eax,ecx    | add ecx,edi                         -> 1  (WAR on ecx allowed, 3.3)
;   mov al,bh      | add ebx,esi                         -> 1  (WAR on ebx)
;   mov [edx],eax  | add edx,4                           -> 1
;   dec ebp        | jnz .mklookup                       -> 1  (flags exception 2, 3.6)
; RUN: analyze --iterations 200
TABLE   equ 0x00700000

start:  xor     ebx, ebx
        xor     ecx, ecx
        mov     esi, 0xC0               ; du = 0.75
        mov     edi, 0x40               ; dv = 0.25
        mov     edx, TABLE
        mov     ebp, 0x10000
.mklookup:
        mov     eax, ecx
        add     ecx, edi                ; update v
        mov     al, bh
        add     ebx, esi                ; update u
        mov     [edx], eax              ; lookup[edx] = u + 256*v
        add     edx, 4
        dec     ebp
        jnz     .mklookup
        ret
