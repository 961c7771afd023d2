; fatmap.txt sections 11-12: the unrolled, self-modifying inner loop. The deltas are
; constant over a triangle, so the offset of pixel i's texel from the scanline's first
; texel is too: `triangle` writes those offsets into the displacements of the unrolled
; code once per triangle, and `span` jumps into that code at the block of its last pixel
; and runs down to pixel 0, right to left as in the seed.
;
; REFERENCE: lookup
; The offsets are section 13's lookup table (tmap_mklookup.asm's builder, u and v from 0
; stepped by the 24:8 deltas, offset = (v & ~0FFh) | u's whole part's low byte): the
; arithmetic is the lookup loop's, not 24:8 (each scanline starts at its first pixel's
; whole u and v; the fractions are dropped, section 14).
; Contract: asm/span_contract.inc. `triangle` patches the first [table_length] pixels
; (at most PIXELS); `span` draws [span_width] <= [table_length] pixels. Registers in the
; unrolled code: esi = texture base + the scanline's first texel (whole u and v),
; edi = destination of pixel 0; pixel i: mov al,[esi+offset_i] / mov [edi+i],al, with
; both displacements 32 bits wide so that every block is BLOCK_BYTES long.
; `start` (at the end of the file, so that its loop is the file's last backward branch)
; patches the code for one 320-pixel scanline and draws it 100 times: an iteration of
; `p5sim analyze` is one call of `span`.
;
; Where the seed differs: it counts 14 bytes per pixel (X*14 = (X<<4)-X-X for the jump);
; the two instructions with 32-bit displacements take 12 (6 + 6), so the jump is
; X*12 = 3X*4, one LEA for 3X and the scale of another. The seed gives no figure.
;
; Prediction, all data in L1 (P5-TIMING.md): 1 clock per pixel, w + 11 per scanline of w
; pixels; 333 per iteration of `start`'s loop (331 for 320 pixels, its call 1 and its
; dec | jnz 1). Each store pairs with the next pixel's load: the load writes al, which
; the store reads, a WAR (3.3); both are 6 bytes, within the 7-byte limit (3.14).
;   mov ecx,[span_width] | mov esi,[texture]                          -> 1
;   xor eax,eax          | mov edi,[span_dest]                        -> 1
;   lea ecx,[ecx+ecx*2]  | mov al,[left_u+2]                          -> 1
;   neg ecx alone (NP, 2.4)                                           -> 1
;   mov ah,[left_v+2] alone (add reads eax, 3.1)                      -> 1
;   add esi,eax          | lea ecx,[unrolled_end+ecx*4]               -> 1  (ecx written
;                                                                     two clocks before)
;   jmp ecx alone (NP, 2 clocks, 11), predicted to its last target (8.10) -> 2
;   mov al,[esi+o(w-1)] alone (the store after it reads al, 3.1)      -> 1
;   mov [edi+i],al       | mov al,[esi+o(i-1)]   for i = w-1 .. 1     -> 1 each
;   mov [edi+0],al alone (RET is NP)                                  -> 1
;   ret alone                                                         -> 2
; 6 + 2 + 1 + (w - 1) + 1 + 2 = w + 11. When the width differs from the last scanline's
; the jump mispredicts: 3 clocks more (8.11).
; The figure above is the pipeline's. The code cache adds, once per triangle, the cost
; of executing code just written (19 clocks per patched line, 10.5), the refill of the
; patched lines, and their first-execution pairing (3.13): the seed's warning of section
; 11 that self-modifying code can make the loop slower. With --perfect-dcache the
; `start` run below also shows bank conflicts between a texel read and its pair's write.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 377 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.bank == 44 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 3210 +- 0.01
; CHECK: summary.stalls.write_buffer == 2833 +- 0.01
; CHECK: summary.stalls.bank == 44 +- 0.01
; CHECK: summary.stalls.multi_cycle == 2 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.72 +- 0.01
; CHECK: workload.stalls_per_pixel.smc == 4.14 +- 0.01
; CHECK: workload.stalls_per_pixel.icache == 3.94 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 22.59 +- 0.01
; CHECK: workload.stalls_per_pixel.icache == 4.80 +- 0.01
; CHECK: workload.stalls_per_pixel.smc == 4.14 +- 0.01
%include "span_contract.inc"

PIXELS          equ 4096                ; the widest scanline: render --size's widest
BLOCK_BYTES     equ 12                  ; the code of one pixel

; Writes each pixel's offset into the displacement of its load, from pixel 0 (the last
; block) up: u and v from 0, stepped by the 24:8 deltas, as tmap_mklookup.asm.
triangle:
        xor     ebx, ebx                ; u = 0
        xor     ecx, ecx                ; v = 0
        mov     esi, [du]
        mov     edi, [dv]
        mov     edx, unrolled_end - BLOCK_BYTES + 2     ; pixel 0's displacement
        mov     ebp, [table_length]
        cmp     ebp, PIXELS
        jbe     .patch
        mov     ebp, PIXELS
.patch: mov     eax, ecx
        add     ecx, edi                ; update v
        mov     al, bh
        add     ebx, esi                ; update u
        mov     [edx], eax              ; offset of pixel i = u + 256 * v
        sub     edx, BLOCK_BYTES        ; the next pixel's block comes before
        dec     ebp
        jnz     .patch
        ret

; The unrolled code, the block of pixel PIXELS-1 first and pixel 0 last. It comes before
; `span`, so that the jump into it never goes to the next instruction, which the BTB
; never predicts (P5-TIMING.md 8.9).
unrolled:
%assign pixel PIXELS-1
%rep PIXELS
        mov     al, [dword esi+0]       ; the offset of this pixel's texel, patched
        mov     [dword edi+pixel], al
%assign pixel pixel-1
%endrep
unrolled_end:
        ret

span:   mov     ecx, [span_width]
        mov     esi, [texture]
        xor     eax, eax
        mov     edi, [span_dest]
        lea     ecx, [ecx+ecx*2]
        mov     al, [left_u+2]          ; whole parts of the first pixel's u and v
        neg     ecx
        mov     ah, [left_v+2]
        add     esi, eax
        lea     ecx, [unrolled_end+ecx*4]       ; the block of pixel width-1
        jmp     ecx

start:  ONE_SCANLINE
        call    triangle
        mov     ebx, 100                ; span leaves ebx alone
.again: call    span
        dec     ebx
        jnz     .again
        ret
