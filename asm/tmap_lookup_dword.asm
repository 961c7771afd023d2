; fatmap.txt section 13: the table-lookup loop unrolled to four pixels written as one
; dword. Seed: "9 (8 if we assume that shl and rol are pairable in the U pipeline) ticks
; per 4 pixel", and "use the other loop for very short lines or to get this one aligned
; on dword and use this for the rest of the scanline".
;
; REFERENCE: lookup
; Contract: asm/span_contract.inc. `triangle` (lookup_table.inc) builds the table of
; texel offsets once per triangle; `start` builds a table and draws one scanline of
; 4 * 320 pixels (more dwords than `p5sim analyze` iterates). `span` draws pixel i from
; texel esi + table[i], as tmap_lookup.asm does: the one-pixel loop (lookup_pixels) up to
; the first dword boundary, this loop for the whole dwords after it, the one-pixel loop
; again for the 0-3 pixels after the last. A scanline of fewer than SHORT_LINE pixels is
; all one-pixel loop (the seed: "use the other loop for very short lines"): it holds at
; most one whole dword, and the branches around it cost more than the dword saves (on
; the mesh with all data in L1, 12.6 ticks per pixel instead of 18.0).
; Dword loop registers (label .inner): esi = texture base + the scanline's start texel,
; ebx/ecx = offsets of the next two texels, edx = pointer to the table entry after them,
; edi = destination - 4, ebp = dwords left (> 0). Each pass loads the next pass's two
; offsets, so the last pass reads the two entries after its pixels: the tail's first
; offsets, or unused (past the table they read whatever memory holds).
;
; Prediction, all data in L1 (P5-TIMING.md): 8 clocks per 4 pixels (2 per pixel), not
; the seed's 9. The seed counts both SHL and ROL as unpairable; SHL by an immediate pairs
; in U (2.2), ROL by an immediate other than 1 does not pair at all (2.4, 15.3: Agner
; measured it; AP-500's table says PU).
;   mov al,[esi+ebx] | mov ebx,[edx]                     -> 1  (WAR on ebx allowed, 3.3)
;   mov ah,[esi+ecx] | mov ecx,[edx+4]                   -> 1
;   shl eax,16       | add edi,4                         -> 1
;   mov al,[esi+ebx] | mov ebx,[edx+8]                   -> 1
;   mov ah,[esi+ecx] | mov ecx,[edx+12]                  -> 1
;   rol eax,16 alone (NP)                                -> 1
;   add edx,16       | mov [edi],eax                     -> 1
;   dec ebp          | jnz .inner                        -> 1  (flags exception 2, 3.6)
; No AGI: every address register is written at least two slots before its use.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 8.488888888888889 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.bank == 0.49 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 81.27 +- 0.01
; CHECK: summary.stalls.dcache == 72.78 +- 0.01
; CHECK: summary.stalls.bank == 0.49 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 12.67 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 3.07 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 0.78 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 17.22 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.76 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 3.07 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        ; four rows' worth, 320 dwords: the steady state of analyze's 100 iterations
        mov     dword [span_width], 4 * 320
        mov     dword [table_length], 4 * 320 + 1
        call    triangle
        call    span
        ret

%include "lookup_table.inc"

SHORT_LINE      equ 8

; tmap_lookup.asm's one-pixel loop for the pixels outside the dwords: ebx = offset of the
; current texel, edx = pointer to the next table entry, edi = destination, ebp = pixels
; (> 0). A routine, called twice, so that the dword loop stays the last backward branch
; of the file (the loop `p5sim analyze` times).
lookup_pixels:
        mov     al, [esi+ebx]           ; get pixel
        mov     ebx, [edx]              ; get offset for next pixel
        mov     [edi], al               ; plot pixel
        add     edx, 4
        inc     edi
        dec     ebp
        jnz     lookup_pixels
        ret

span:   LOOKUP_SPAN_START
        mov     edi, [span_dest]
        mov     ecx, [span_width]
        cmp     ecx, SHORT_LINE
        jae     .long
        mov     ebp, ecx
        call    lookup_pixels
        ret
.long:  mov     ebp, edi
        neg     ebp
        and     ebp, 3                  ; pixels before the first dword boundary
        jz      .dwords
        cmp     ebp, ecx
        jb      .head
        mov     ebp, ecx                ; the scanline ends before it
.head:  sub     ecx, ebp                ; pixels from the boundary on
        call    lookup_pixels
.dwords:
        mov     ebp, ecx
        shr     ebp, 2                  ; whole dwords
        jz      .tail
        push    ecx                     ; the loop needs every register
        mov     ecx, [edx]              ; the second texel's offset
        add     edx, 4
        sub     edi, 4
.inner: mov     al, [esi+ebx]           ; get pixel #1
        mov     ebx, [edx]
        mov     ah, [esi+ecx]           ; get pixel #2
        mov     ecx, [edx+4]
        shl     eax, 16                 ; move pixels 1 and 2 to the high word
        add     edi, 4
        mov     al, [esi+ebx]           ; get pixel #3
        mov     ebx, [edx+8]
        mov     ah, [esi+ecx]           ; get pixel #4
        mov     ecx, [edx+12]
        rol     eax, 16                 ; swap the high and low words
        add     edx, 16
        mov     [edi], eax              ; plot all 4 pixels
        dec     ebp
        jnz     .inner
        pop     ecx
        add     edi, 4                  ; back to the one-pixel loop's registers
        sub     edx, 4
.tail:  and     ecx, 3                  ; pixels after the last dword
        jz      .done
        mov     ebp, ecx
        call    lookup_pixels
.done:  ret
