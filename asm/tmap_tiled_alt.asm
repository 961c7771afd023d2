; fatmap.txt section 20, Russel Simmons' second idea: tmap_tiled.asm drawing successive
; scanlines in alternate directions, even rows left to right and odd rows right to left
; (by [span_y]), so that a scanline starts in the tiles where the one above it ended and
; finds them still in the cache.
;
; REFERENCE: tiled
; Contract: asm/span_contract.inc, as tmap_tiled.asm; a scanline drawn right to left
; starts at its last pixel, u and v stepped there with IMUL, and steps by -du, -dv, which
; `triangle` spreads too: every pixel gets the texel it gets left to right. `start` draws
; one 320-pixel scanline on row 0.
; Inner loop registers (TILED_PIXELS, both directions): as in tmap_tiled.asm, with
; esi, ebp = the spread step to the next pixel drawn and edi counting down from the last
; pixel on odd rows.
;
; Prediction, all data in L1 (P5-TIMING.md): 6 clocks per pixel in either direction, the
; pairs of tmap_tiled.asm (dec edi pairs as inc edi does). The right-to-left setup adds
; two IMULs (9 clocks each, not pairable, 11) per odd row. The seed gives no code.
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 6 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 17.17 +- 0.01
; CHECK: summary.stalls.dcache == 9.23 +- 0.01
; CHECK: summary.stalls.write_buffer == 1.93 +- 0.01
; RUN: render --scene mesh --perfect-dcache
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 22.68 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 3.51 +- 0.01
; CHECK: workload.stalls_per_pixel.branch_mispredict == 3.01 +- 0.01
; RUN: render --scene mesh
; CHECK: workload.mismatched_pixels == 0
; CHECK: workload.ticks_per_pixel == 27.09 +- 0.01
; CHECK: workload.stalls_per_pixel.dcache == 4.19 +- 0.01
; CHECK: workload.stalls_per_pixel.multi_cycle == 3.51 +- 0.01
%include "span_contract.inc"
%include "tiled_texture.inc"

start:  ONE_SCANLINE
        mov     dword [span_y], 0       ; an even row: left to right
        call    triangle
        call    span
        ret

span:   mov     eax, [span_y]
        mov     ecx, [left_u]
        mov     edx, [left_v]
        mov     edi, [span_dest]
        test    al, 1
        mov     eax, [table]
        jz      .rightward
        ; leftward, from the last pixel: u, v and its address stepped width-1 times
        mov     ebx, [span_width]
        dec     ebx
        add     edi, ebx
        mov     esi, [dudx]
        imul    esi, ebx
        add     ecx, esi
        mov     esi, [dvdx]
        imul    esi, ebx
        add     edx, esi
        mov     esi, [eax+8]            ; -du spread
        mov     ebp, [eax+12]           ; -dv spread
        TILED_START
        mov     eax, [span_width]
        TILED_PIXELS dec
        ret
        ; the rightward loop comes last: `p5sim analyze` times the file's last loop
.rightward:
        mov     esi, [eax]              ; du spread
        mov     ebp, [eax+4]            ; dv spread
        TILED_START
        mov     eax, [span_width]
        TILED_PIXELS inc
        ret
