; The example of docs/json.md: a loop with an address generation interlock.
start:  mov     ecx, 2
.next:  add     esi, 4
        mov     eax, [esi]
        dec     ecx
        jnz     .next
        ret
