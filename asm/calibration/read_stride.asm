; Calibration, fatmap.txt (the seed) section 20: the cost of a line fill on the seed's
; Pentium 120 (L1 8+8 KiB, L2 256 KiB), read back through the seed's strided loop:
;   mov al,[esi] / add esi,ofs / dec ecx / jnz, 1000 turns, ofs = 1, 2, 4 ... 256
; with ofs in ebp (--reg ebp=ofs; add esi,ebp pairs and times as add esi,imm). edx is the
; number of 32-byte lines read first, one byte each, from the loop's data: 0 leaves the
; data in RAM (first touch; the seed flushed L2 with a 256 KiB read), 4096 reads the
; seed's 128 KiB chunk, so that the loop's lines sit in L2 but have left L1 (8000 for
; ofs 256, whose 256000 bytes reach past 128 KiB). The data starts 4 KiB into an L2
; "page" so that it never shares a direct-mapped L2 line with the code at 0x400000.
; --warmup 8 leaves out the first turns (and the warming pass); the remaining 992 turns
; are whole lines at every ofs.
;
; Model: the load misses once every 32/ofs turns (every turn from ofs 32) and waits for
; the whole fill: 18 clocks from L2, 42 from RAM (l2_fill_clocks, ram_fill_clocks); all
; else is read_overhead.asm's 2 clocks. So a turn takes 2 + fill * min(ofs, 32) / 32.
;   ofs        1      2      4     8    16  32..256
;   L2       2.56   3.13   4.25  6.50 11.00  20
;   RAM      3.31   4.63   7.25 12.50 23.00  44
; Load cost as the seed measured it (the turn minus the mov al,cl loop's 2): L2 0.56 at
; ofs 1 and 18 from ofs 32, RAM 1.31 and 42. The seed's table of the other strides is
; not in its text.
;
; Where the seed differs: its ofs-1 figures are 1.1 (L2) and 2.0 (RAM), which it reads
; as 0.5 + 18/32 = 1.06 and 0.5 + 40/32 = 1.75. Its 0.5 is the load's own half clock (the
; share of a paired instruction in a 2-clock turn, the "theoretical 0.5 clock tick" of
; its section 19), which the difference of the two loops already cancels: no mechanism
; of P5-TIMING.md adds half a clock per hit after a fill, and the model adds none. On the
; seed's reckoning (turn - 1.5) the model gives 1.06 and 1.81, within 4% and 10% of the
; seed; the rest of the RAM figure (2.0 against 1.81, a fill of 48 at ofs 1 against
; 40-45 at large strides) would be DRAM paging, which the model does not have.
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=1 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 2.5625 +- 0.01
; CHECK: summary.stalls.dcache == 0.5625 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=2 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 3.125 +- 0.01
; CHECK: summary.stalls.dcache == 1.125 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=4 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 4.25 +- 0.01
; CHECK: summary.stalls.dcache == 2.25 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=8 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 6.5 +- 0.01
; CHECK: summary.stalls.dcache == 4.5 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=16 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 11 +- 0.01
; CHECK: summary.stalls.dcache == 9 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=32 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 20 +- 0.01
; CHECK: summary.stalls.dcache == 18 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=64 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 20 +- 0.01
; CHECK: summary.stalls.dcache == 18 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=128 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 20 +- 0.01
; CHECK: summary.stalls.dcache == 18 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=256 --reg edx=8000
; CHECK: summary.ticks_per_iteration == 20 +- 0.01
; CHECK: summary.stalls.dcache == 18 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=1 --reg edx=0
; CHECK: summary.ticks_per_iteration == 3.3125 +- 0.01
; CHECK: summary.stalls.dcache == 1.3125 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=2 --reg edx=0
; CHECK: summary.ticks_per_iteration == 4.625 +- 0.01
; CHECK: summary.stalls.dcache == 2.625 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=4 --reg edx=0
; CHECK: summary.ticks_per_iteration == 7.25 +- 0.01
; CHECK: summary.stalls.dcache == 5.25 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=8 --reg edx=0
; CHECK: summary.ticks_per_iteration == 12.5 +- 0.01
; CHECK: summary.stalls.dcache == 10.5 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=16 --reg edx=0
; CHECK: summary.ticks_per_iteration == 23 +- 0.01
; CHECK: summary.stalls.dcache == 21 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=32 --reg edx=0
; CHECK: summary.ticks_per_iteration == 44 +- 0.01
; CHECK: summary.stalls.dcache == 42 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=64 --reg edx=0
; CHECK: summary.ticks_per_iteration == 44 +- 0.01
; CHECK: summary.stalls.dcache == 42 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=128 --reg edx=0
; CHECK: summary.ticks_per_iteration == 44 +- 0.01
; CHECK: summary.stalls.dcache == 42 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=256 --reg edx=0
; CHECK: summary.ticks_per_iteration == 44 +- 0.01
; CHECK: summary.stalls.dcache == 42 +- 0.01
start:  mov edi, 0x1001000
        test edx, edx
        jz measure
warm:   mov al, [edi]
        add edi, 32
        dec edx
        jnz warm
measure:
        mov ecx, 1000
        mov esi, 0x1001000
next:   mov al, [esi]
        add esi, ebp
        dec ecx
        jnz next
        ret
