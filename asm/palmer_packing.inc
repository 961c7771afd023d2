; Sean L. Palmer's register packing (fatmap.txt section 9), shared by tmap_palmer_rtl.asm
; and tmap_palmer_ltr.asm; workloads/reference_spans.cpp (PalmerRegisters) computes the
; same registers for the reference span.
;
; In (24:8, any upper bits): eax = u and ebx = v of the pixel the loop draws first,
; ebp = du and ecx = dv, the step to the next pixel it draws.
; Out: edx = TTYX (texture base, v whole, u whole), ebx = x0Yy (u fraction, 0, v whole,
; v fraction), ecx = hmVv (du fraction, m, dv whole, dv fraction), ebp = 000H (du whole);
; m = 0FFh when the v step is negative, else 0. eax is clobbered.
%macro PALMER_PACKING 0
        mov     edx, [texture]
        mov     dl, ah                  ; X
        shl     eax, 24                 ; x
        and     ebx, 0xFFFF             ; Yy
        or      ebx, eax                ; ebx = x0Yy
        mov     dh, bh                  ; edx = TTYX (the seed's loop prologue, early:
                                        ; right before the loop's load it is an AGI)
        mov     eax, ecx
        sar     eax, 31                 ; -1 for a negative v step, else 0
        and     eax, 0x00FF0000         ; m
        and     ecx, 0xFFFF             ; Vv
        or      ecx, eax
        mov     eax, ebp
        shl     eax, 24                 ; h
        or      ecx, eax                ; ecx = hmVv
        shr     ebp, 8
        and     ebp, 0xFF               ; ebp = 000H
%endmacro
