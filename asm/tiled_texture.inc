; fatmap.txt section 20's tiled texture, shared by tmap_tiled.asm and tmap_tiled_alt.asm;
; workloads/reference_spans (tiled_offset, tiled_layout) is the same layout in C++, and
; `p5sim render` stores the texture this way for a loop whose reference is `tiled`.
;
; The layout is Russel Simmons' reordering: 8x4-texel tiles, each one 32-byte line (4 rows
; of 8 texels), stored column by column (tile index = (u >> 3) * 64 + (v >> 2)), so that a
; texel's offset is
;   u bits 3-7 (15..11) | v bits 0-7 (10..3) | u bits 0-2 (2..0)
; v's bits are contiguous; u's have a gap, which v fills.
;
; The loop keeps u and v in 16:16 with their whole parts spread to where the offset needs
; them, 16 bits higher, and ones in every other bit of the high half:
;   u: 31..27 u bits 3-7, 26..19 ones (the gap), 18..16 u bits 0-2, 15..0 fraction
;   v: 31..27 ones, 26..19 v bits 0-7, 18..16 ones, 15..0 fraction
; The seed's bit-gap trick: ones in a gap pass a carry across it, so adding a delta in the
; same spread form (zeros in the gaps) steps the coordinate exactly (modulo 256 texels);
; an OR puts the ones back after the add. With ones wherever the other coordinate's bits
; go, u AND v is the offset in the high half.
GAP_U           equ 0x07F80000
GAP_V           equ 0xF8070000

; A 16:16 value in %1 spread as u (zeros in the gap); %2 is clobbered.
%macro SPREAD_U 2
        mov     %2, %1
        and     %1, 0x0007FFFF          ; fraction and u bits 0-2
        shl     %2, 8
        and     %2, 0xF8000000          ; u bits 3-7
        or      %1, %2
%endmacro

; A 16:16 value in %1 spread as v (zeros in the gaps); %2 is clobbered.
%macro SPREAD_V 2
        mov     %2, %1
        and     %1, 0x0000FFFF          ; fraction
        shl     %2, 3
        and     %2, 0x07F80000          ; v bits 0-7
        or      %1, %2
%endmacro

; Once per triangle: [table] = du, dv spread, then -du, -dv spread (for a scanline drawn
; right to left).
triangle:
        mov     edi, [table]
        mov     eax, [dudx]
        SPREAD_U eax, ebx
        mov     [edi], eax
        mov     eax, [dvdx]
        SPREAD_V eax, ebx
        mov     [edi+4], eax
        mov     eax, [dudx]
        neg     eax
        SPREAD_U eax, ebx
        mov     [edi+8], eax
        mov     eax, [dvdx]
        neg     eax
        SPREAD_V eax, ebx
        mov     [edi+12], eax
        ret

; From ecx = u, edx = v (16:16) of the pixel drawn first and esi = du, ebp = dv spread
; (the step to the next pixel drawn): ebx = the first texel's offset, ecx = the next u
; spread (the loop puts the gap's ones back), edx = the next v spread with its ones.
%macro TILED_START 0
        SPREAD_U ecx, ebx
        or      ecx, GAP_U
        SPREAD_V edx, ebx
        or      edx, GAP_V
        mov     ebx, ecx
        and     ebx, edx
        shr     ebx, 16
        add     ecx, esi
        add     edx, ebp
        or      edx, GAP_V
%endmacro

; The inner loop, from TILED_START's registers with edi = the first pixel's address and
; eax = pixels (> 0); %1 = inc or dec: left to right or right to left. The texel is read
; at TEXTURE_BASE as a displacement: no register is left for [texture]. The offset
; register takes the texel (bl), so that eax is free for the count.
%macro TILED_PIXELS 1
%%pixel:
        mov     bl, [ebx+TEXTURE_BASE]  ; get the texel
        or      ecx, GAP_U              ; u's gap back to ones
        mov     [edi], bl               ; plot
        mov     ebx, ecx
        and     ebx, edx                ; the next offset, in the high half
        add     ecx, esi                ; update u
        shr     ebx, 16
        add     edx, ebp                ; update v
        or      edx, GAP_V
        %1      edi
        dec     eax
        jnz     %%pixel
%endmacro
