; draw(dest, width, u, v, du, dv): section 7's texels, cdecl.
global draw
section .text
draw:   push    ebx
        push    esi
        push    edi
        push    ebp
        mov     edi, [esp+20]
        mov     ecx, [esp+24]
        mov     esi, [esp+28]
        mov     edx, [esp+32]
.pixel: mov     eax, edx
        mov     ebx, esi
        and     eax, 0xFF00
        shr     ebx, 8
        and     ebx, 0xFF
        add     esi, [esp+36]
        add     edx, [esp+40]
        mov     al, [eax+ebx+0x500000]
        mov     [edi], al
        inc     edi
        dec     ecx
        jnz     .pixel
        pop     ebp
        pop     edi
        pop     esi
        pop     ebx
        ret
