; First execution (P5-TIMING 3.13): code that has not run before pairs only after a
; 1-byte instruction. Run once, the two loads run alone.
; RUN: analyze --iterations 1 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 5
; CHECK: summary.stalls.multi_cycle == 1
start:  mov eax, [esi]
        mov ebx, [esi+4]
        inc edi
        dec ebp
        ret
