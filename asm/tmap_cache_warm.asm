; fatmap.txt section 19: Juan Carlos Arevalo Baeza's loop, which reads a byte of each
; 32-byte destination line before writing into it. The Pentium's L1 does not allocate on
; a write miss (P5-TIMING.md 9.3): a pixel written to a line that is not cached goes to
; the bus (the seed measured 8 clocks), while after the read the line is in L1 and every
; write to it hits. The read's line fill is paid once per 32 pixels.
;
; REFERENCE: 24.8
; Contract: asm/span_contract.inc. `span` draws the scanline one destination line at a
; time: it touches the line at the next pixel, then draws the pixels up to the line's end
; (or the scanline's) with the 4-tick inner loop run left to right. `start` draws a
; 3200-pixel run (100 lines, so that `p5sim analyze` has 100 iterations of the line
; loop; the analysed branch is the line loop's).
; Inner loop registers (label .inner): ebx = texture base, bl = u and bh = v whole parts;
; ecx = u (24:8), ebp = du (24:8); dh = v fraction, dl = dv fraction, ah = dv whole
; part; esi = end of the line's pixels, edi = minus the pixels left in the line: pixel at
; [esi+edi]. Line loop (label .line): edi = the next pixel; [esp] = end of the scanline.
;
; Where the seed differs: it runs Sean Palmer's inner loop right to left in chunks of 32
; pixels counted from the scanline's right end, which straddle lines; its reads still
; reach every line first, since each chunk's far end shares a line with the next chunk's
; first pixel. Here the chunks are the lines themselves, and the inner loop is section
; 9's 4-tick loop with a negative index, so that it runs left to right and its setup
; needs no multiplication.
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel in the inner loop (the
; seed's 4-tick loop, with inc edi for dec esi), 140 per full line of 32 pixels; the seed
; gives no figure.
;   add ecx,ebp    | mov al,[ebx]                        -> 1
;   mov bl,ch      | add dh,dl                           -> 1
;   adc bh,ah      | mov [esi+edi],al                    -> 1  (ADC is PU, 2.2)
;   inc edi        | jnz .inner                          -> 1  (3.6)
; Per line, 4 x 32 = 128 clocks of inner loop and 12 around them:
;   mov al,[edi]   | lea esi,[edi+32]                    -> 1  (edi written two clocks
;                                                              before: no AGI, 6.2)
;   and esi,-32 alone (cmp reads esi, 3.1)               -> 1
;   cmp esi,[esp]  | jbe .chunk                          -> 2  (read/modify, 4.2)
;   the first iteration pairs differently, 5 clocks:
;     sub edi,esi  | add ecx,ebp                         -> 1
;     mov al,[ebx] | mov bl,ch                           -> 1
;     add dh,dl alone (ADC is PU: not in V, 2.2)         -> 1
;     adc bh,ah    | mov [esi+edi],al                    -> 1
;     inc edi      | jnz .inner                          -> 1
;   the last jnz falls through: predicted taken, a V-pipe flush -> 4 (8.11)
;   mov edi,esi    | cmp esi,[esp]                       -> 2
;   jb .line alone (the pair before it is full)          -> 1
; 4 + 5 + 31 x 4 + 4 + 2 + 1 = 140.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 140 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.branch_mispredict == 4 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 322.34 +- 0.01
; CHECK: summary.stalls.dcache == 182.34 +- 0.01
; CHECK: summary.stalls.branch_mispredict == 4 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.23 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 1.87 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 1.22 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 19.86 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 5.62 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 1.87 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        mov     dword [span_width], 3200
        call    span
        ret

span:   mov     edi, [span_dest]        ; the next pixel
        mov     eax, [span_width]
        add     eax, edi
        push    eax                     ; [esp] = end of the scanline
        mov     ebx, [texture]
        mov     ecx, [left_u]
        shr     ecx, 8                  ; make it 24:8
        mov     ebp, [du]
        mov     dl, [dv]                ; fractional part of delta v
        mov     dh, [left_v+1]          ; fractional part of current v
        mov     ah, [dv+1]              ; whole part of delta v
        mov     bh, [left_v+2]          ; whole part of current v
        mov     bl, ch
.line:  mov     al, [edi]               ; read the line into the cache before writing it
        lea     esi, [edi+32]
        and     esi, -32                ; start of the next line
        cmp     esi, [esp]
        jbe     .chunk
        mov     esi, [esp]              ; the scanline ends in this line
.chunk: sub     edi, esi                ; minus the pixels up to esi
.inner: add     ecx, ebp                ; update u
        mov     al, [ebx]               ; get pixel
        mov     bl, ch
        add     dh, dl                  ; update fractional part of v
        adc     bh, ah                  ; + whole part of dv (+carry)
        mov     [esi+edi], al           ; plot pixel
        inc     edi
        jnz     .inner
        mov     edi, esi                ; the next pixel
        cmp     esi, [esp]
        jb      .line
        pop     eax
        ret
