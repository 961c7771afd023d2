; fatmap.txt section 13: the table-lookup inner loop. Each pixel's texel offset comes from
; a precalculated table of dwords (built by lookup_table.inc), so the texture needs no
; alignment. Seed: "should be 4 clock ticks per pixel on a Pentium".
;
; REFERENCE: lookup
; Contract: asm/span_contract.inc. `triangle` (lookup_table.inc) builds the table of
; texel offsets once per triangle; `span` draws a scanline from it; `start` builds a table
; and draws one 320-pixel scanline for `p5sim analyze`.
; The seed's setup leaves ebx unset; here ebx starts as table[0] = 0 and edx points at
; table[1], so that pixel i reads offset table[i]. The texture needs no alignment; the
; scanline starts at its first pixel's whole u and v (section 14's distortion).
; Inner loop registers (label .inner): esi = texture base + the scanline's start texel,
; ebx = offset of the current texel, edx = pointer to the next table entry,
; edi = destination, ebp = pixels left (> 0).
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per pixel; the seed agrees.
;   mov al,[esi+ebx] | mov ebx,[edx]                     -> 1  (WAR on ebx allowed, 3.3)
;   mov [edi],al     | add edx,4                         -> 1
;   inc edi          | dec ebp                           -> 1
;   jnz .inner alone in U                                -> 1
; No AGI: ebx and edx are written two slots before their next use as addresses.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 4.111111111111111 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; CHECK: summary.stalls.bank == 0.11 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 26.24 +- 0.01
; CHECK: summary.stalls.dcache == 20.91 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.22 +- 0.01
; CHECK: summary.stalls.bank == 0.11 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 10.10 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.10 +- 0.01
; CHECK: workload.stalls_per_pixel.btb_misapplied == 0.76 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 14.82 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 3.80 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 2.10 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    triangle
        call    span
        ret

%include "lookup_table.inc"

span:   LOOKUP_SPAN_START
        mov     edi, [span_dest]
        mov     ebp, [span_width]
.inner: mov     al, [esi+ebx]           ; get pixel
        mov     ebx, [edx]              ; get offset for next pixel
        mov     [edi], al               ; plot pixel
        add     edx, 4
        inc     edi
        dec     ebp
        jnz     .inner
        ret
