; writes three instructions into a stack buffer and calls them
start:  sub     esp, 16
        mov     dword [esp], 0xc3404040   ; inc eax x3, ret
        call    esp
        add     esp, 16
        ret
