; ESP exception (P5-TIMING 3.8, 6.5): an explicit ESP write is an ordinary register
; write: the stores after SUB ESP are RAWs, and their addresses wait for an AGI.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 9
; CHECK: summary.stalls.agi == 1
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ecx, 1000
top:    sub esp, 12
        mov [esp+8], eax
        mov [esp+4], ebx
        mov [esp], edx          ; argument
        call work
        mov ebx, [esp+4]
        mov eax, [esp+8]
        add esp, 12
        dec ecx
        jnz top
        ret
work:   ret
