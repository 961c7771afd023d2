; fatmap.txt section 13: the loop that builds the lookup table of texel offsets,
; lookup[i] = (u >> 8) + (v & ~0xFF) with u, v stepped by du, dv (24:8). The loop is the
; `triangle` routine of lookup_table.inc (its register contract is there); `start` builds
; the table of one 320-pixel scanline (asm/span_contract.inc) for `p5sim analyze`.
;
; Prediction, all data in L1 (P5-TIMING.md): 4 clocks per entry; the seed gives no figure.
;   mov eax,ecx    | add ecx,edi                         -> 1  (WAR on ecx allowed, 3.3)
;   mov al,bh      | add ebx,esi                         -> 1  (WAR on ebx)
;   mov [edx],eax  | add edx,4                           -> 1
;   dec ebp        | jnz .mklookup                       -> 1  (flags exception 2, 3.6)
;
; Expectations for `p5sim check` (tools/test runs them): all data in L1 (the figure
; derived above), then with the p54c-120 memory system.
; RUN: analyze --perfect-dcache
; CHECK: summary.ticks_per_iteration == 4 +- 0
; CHECK: summary.stalls.agi == 0 +- 0.01
; RUN: analyze
; CHECK: summary.ticks_per_iteration == 10 +- 0.01
; CHECK: summary.stalls.write_buffer == 6 +- 0.01
%include "span_contract.inc"

start:  ONE_SCANLINE
        call    triangle
        ret

%include "lookup_table.inc"
