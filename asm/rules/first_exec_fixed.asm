; First execution (P5-TIMING 3.13): the 1-byte INC and DEC as the U members, so both
; pairs form on the first run too.
; RUN: analyze --iterations 1 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 4
; CHECK: summary.stalls.multi_cycle == 1
start:  inc edi
        mov eax, [esi]
        dec ebp
        mov ebx, [esi+4]
        ret
