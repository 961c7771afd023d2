; Two slots share a BTB key: after the slot of `jnz skip`, either F (whose jmp makes and
; strengthens the entry) or T (no branch: the entry weakens each time it predicts a jump
; there, 8.7) issues. Three T's a turn take the entry down to a not-taken state, where T
; no longer changes it and is remembered; then F raises it again, and T's next replay
; must see the new prediction.
start:  mov     ecx, 400
        xor     ebx, ebx
top:    inc     ebx
        test    ebx, 3
        jnz     skip
        mov     eax, 1          ; F
        jmp     join
skip:   mov     edx, 2          ; T
        mov     esi, 3
join:   dec     ecx
        jnz     top
        ret
