; fatmap.txt section 13's lookup table, shared by tmap_lookup.asm and
; tmap_lookup_dword.asm; workloads::lookup_table is the same table in C++.
;
; `triangle` (asm/span_contract.inc) fills [table] with [table_length] dwords:
; entry i = (v & ~0FFh) | u's whole part's low byte, u and v starting at 0 and stepped by
; [du], [dv] (24:8): the offset of pixel i's texel from the scanline's first texel.
; Builder loop registers (label .mklookup): ebx = u, ecx = v; esi = du, edi = dv;
; edx = table pointer; ebp = entries left (> 0). tmap_mklookup.asm times this loop.
triangle:
        xor     ebx, ebx                ; u = 0
        xor     ecx, ecx                ; v = 0
        mov     esi, [du]
        mov     edi, [dv]
        mov     edx, [table]
        mov     ebp, [table_length]
.mklookup:
        mov     eax, ecx
        add     ecx, edi                ; update v
        mov     al, bh
        add     ebx, esi                ; update u
        mov     [edx], eax              ; table[i] = u + 256 * v
        add     edx, 4
        dec     ebp
        jnz     .mklookup
        ret

; A span's start: esi = texture base + the scanline's first texel (whole parts of the first
; pixel's u and v: its fractions are ignored, section 14), ebx = table[0] = 0, the offset
; of the first texel, edx = the address of table[1]. eax is clobbered.
%macro LOOKUP_SPAN_START 0
        mov     esi, [texture]
        xor     eax, eax
        mov     al, [left_u+2]
        mov     ah, [left_v+2]
        add     esi, eax
        mov     edx, [table]
        add     edx, 4
        xor     ebx, ebx
%endmacro
