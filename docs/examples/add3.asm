; Called from C (docs/examples/outer.c): returns its argument plus 3, cdecl.
global add3
section .text
add3:   mov     eax, [esp+4]
        add     eax, 3
        ret
