; writes 2 MiB of zeros through the sandbox, a page at a time
start:  mov     edi, 0x10000000
        mov     ecx, 512
.page:  mov     dword [edi], 0
        add     edi, 4096
        dec     ecx
        jnz     .page
        ret
