; ESP exception (P5-TIMING 3.8, 6.5): PUSH+PUSH, PUSH+CALL and POP+POP pair although all
; change ESP, and their ESP changes cause no AGI. ADD ESP,4 then POP would (6.5), so the
; argument is popped into a scratch register.
; RUN: analyze --iterations 20 --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 7
; CHECK: summary.stalls.agi == 0
; CHECK: summary.stalls.multi_cycle == 1
start:  mov ecx, 1000
top:    push eax
        push ebx
        push edx                ; argument
        call work
        pop edx
        pop ebx
        pop eax
        dec ecx
        jnz top
        ret
work:   ret
