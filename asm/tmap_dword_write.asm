; fatmap.txt section 19: "collect 4 pixels in a 32 bit register and write all 4 pixels at
; a time as a aligned dword", here with section 9's first traditional loop, the one the
; seed says could be unrolled this way because eax only holds the pixel. A write that
; misses L1 costs about 8 clocks on the seed's Pentium (no write-allocate, P5-TIMING.md
; 9.3); one dword write per 4 pixels splits that over four pixels.
;
; REFERENCE: 24.8
; Contract: asm/span_contract.inc (`span` per scanline; `start` draws a 3200-pixel run,
; 800 dwords, so that `p5sim analyze` reaches its 100 iterations inside the dword loop). The scanline is cut at dword boundaries: up to 3 head
; pixels byte by byte up to the first boundary, whole dwords, up to 3 tail pixels after
; the last boundary (a scanline without a whole dword is all head and tail).
; Registers, in every part: ebx = texture base with bl/bh = u/v whole parts of the pixel
; about to be drawn; ecx = u, edx = v (24:8) of the pixel after it; esi = du, ebp = dv
; (24:8); edi = destination; eax = pixels. On the stack: [esp] = end of the head,
; [esp+4] = end of the dwords, [esp+8] = end of the scanline.
;
; Prediction, all data in L1 (P5-TIMING.md): 15 clocks per 4 pixels (3.75 per pixel)
; in the dword loop (label .quad); the seed gives no figure. Pixels 0 and 1 go to al
; and ah, SHL moves them to the high half, pixels 2 and 3 go to al and ah, ROL by 16
; swaps the halves so that pixel 0 is the low byte.
;   mov al,[ebx]   | mov bl,ch                           -> 1  (WAR on ebx, 3.3)
;   mov bh,dh      | add ecx,esi                         -> 1
;   add edx,ebp    | add edi,4                           -> 1  (fills the clock that
;                                                              keeps the next load from
;                                                              an AGI on ebx, 6.1)
;   mov ah,[ebx]   | mov bl,ch                           -> 1
;   mov bh,dh      | add ecx,esi                         -> 1
;   shl eax,16     | add edx,ebp                         -> 1  (SHL by an immediate is PU)
;   mov al,[ebx]   | mov bl,ch                           -> 1
;   mov bh,dh      | add ecx,esi                         -> 1
;   add edx,ebp    | cmp edi,[esp+4]                     -> 2  (read/modify in V, 4.2)
;   mov ah,[ebx]   | mov bl,ch                           -> 1
;   mov bh,dh      | lea ecx,[ecx+esi]                   -> 1
;   lea edx,[edx+ebp] alone (ROL is not pairable)        -> 1
;   rol eax,16 alone (ROL by an immediate other than 1 is NP, 2.4, 15.3) -> 1
;   mov [edi-4],eax | jne .quad                          -> 1
; The last two steps are LEAs because LEA leaves the flags alone: the ZF of the CMP
; reaches the JNE (ROL writes only CF and OF). Two MOVs into al and ah never pair
; (partial registers are the whole register, 3.4), hence one load per pair.
; Head and tail pixels take 6 clocks each (mov al,[ebx] | mov bl,ch; mov bh,dh | add
; ecx,esi; add edx,ebp | mov [edi],al; inc edi; cmp edi,[esp] | je 2).
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 15 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 63 +- 0.01
; CHECK: summary.stalls.dcache == 48 +- 0.01
; CHECK: summary.stalls.multi_cycle == 1 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 22.36 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.65 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 2.34 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 25.96 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.60 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.65 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        mov     dword [span_width], 3200
        call    span
        ret

; One pixel byte by byte, as the first traditional loop draws it.
%macro PIXEL 0
        mov     al, [ebx]
        mov     bl, ch
        mov     bh, dh
        add     ecx, esi
        add     edx, ebp
        mov     [edi], al
        inc     edi
%endmacro

; Up to 3 pixels, until edi reaches the address in %1; a part never has more.
%macro UP_TO_3_PIXELS 1
%rep 3
        cmp     edi, %1
        je      %%done
        PIXEL
%endrep
%%done:
%endmacro

; min(%1, %2) into %1, unsigned, without a branch; %3 is clobbered.
%macro MIN_UNSIGNED 3
        sub     %1, %2
        sbb     %3, %3                  ; all ones when %1 was below %2
        and     %1, %3
        add     %1, %2
%endmacro

span:   mov     edi, [span_dest]
        mov     eax, [span_width]
        add     eax, edi                ; end of the scanline
        lea     esi, [edi+3]
        and     esi, -4                 ; the first dword boundary at or after dest
        MIN_UNSIGNED esi, eax, ecx      ; end of the head
        mov     ebp, eax
        and     ebp, -4                 ; the last dword boundary at or before the end
        ; the end of the dwords is max(that, end of the head): min(-that, -head) negated
        neg     ebp
        neg     esi
        MIN_UNSIGNED ebp, esi, ecx
        neg     ebp
        neg     esi
        push    eax
        push    ebp
        push    esi
        mov     ecx, [left_u]           ; current u
        mov     edx, [left_v]           ; current v
        shr     ecx, 8                  ; make them 24:8
        shr     edx, 8
        mov     ebx, [texture]
        mov     bl, ch                  ; make ebx point to the first texel
        mov     bh, dh
        mov     esi, [du]
        mov     ebp, [dv]
        add     ecx, esi                ; u and v of the second pixel
        add     edx, ebp
        UP_TO_3_PIXELS [esp]
        cmp     edi, [esp+4]
        je      .tail
.quad:  mov     al, [ebx]               ; pixel 0
        mov     bl, ch
        mov     bh, dh
        add     ecx, esi
        add     edx, ebp
        add     edi, 4
        mov     ah, [ebx]               ; pixel 1
        mov     bl, ch
        mov     bh, dh
        add     ecx, esi
        shl     eax, 16                 ; pixels 0 and 1 to the high half
        add     edx, ebp
        mov     al, [ebx]               ; pixel 2
        mov     bl, ch
        mov     bh, dh
        add     ecx, esi
        add     edx, ebp
        cmp     edi, [esp+4]            ; last dword? (LEAs below keep ZF)
        mov     ah, [ebx]               ; pixel 3
        mov     bl, ch
        mov     bh, dh
        lea     ecx, [ecx+esi]
        lea     edx, [edx+ebp]
        rol     eax, 16                 ; pixels 0, 1, 2, 3 from the low byte up
        mov     [edi-4], eax            ; plot all 4 pixels
        jne     .quad
.tail:  UP_TO_3_PIXELS [esp+8]
        add     esp, 12
        ret
