; Calibration, fatmap.txt (the seed) section 20: the overhead of the strided read loop,
; timed as the seed did by putting `mov al, cl` in place of the load. The seed measured
; "exactly 2 clock ticks per turn": mov | add and dec | jnz pair (P5-TIMING 1.8, 3.3).
; read_stride.asm subtracts this loop's time from the load loop's.
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=32
; CHECK: summary.ticks_per_iteration == 2 +- 0
start:  mov ecx, 1000
        mov esi, 0x1001000
next:   mov al, cl
        add esi, ebp
        dec ecx
        jnz next
        ret
