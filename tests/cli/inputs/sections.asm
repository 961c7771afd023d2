; Sections in every order NASM allows: data before the code, .rodata, a named data
; section, code in a second section, and .bss (zeroed, and mapped in strict mode).
; RUN: analyze --strict-memory --iterations 1
; CHECK: summary.instructions == 9 +- 0
; CHECK: instructions.7.line == 22 +- 0
; CHECK: instructions.8.executed == 1 +- 0
section .data
count:  dd 40
section .rodata
step:   dd 2
section tables
table:  dd 5, 6, 7
section .text
start:  mov eax, [count]
        add eax, [step]
        call helper
        mov [buffer + 60], eax
        mov ecx, [buffer]
        add eax, ecx
        ret
section more_code
helper: mov ebx, [table + 8]
.done:  ret
section .bss
buffer: resd 16
