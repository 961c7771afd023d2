; Calibration, fatmap.txt (the seed) section 19: "Writing to a byte (or aligned word or
; dword) that is not present in the L1 cache takes 8 clock ticks (no matter if the byte
; is present in the L2 cache). If the byte is present in the L1 cache, the same mov
; instruction takes the theoretical 0.5 clock tick." The seed gives no loop; this is
; section 20's strided loop with a store:
;   mov [esi],al / add esi,ebp / dec ecx / jnz, 1000 turns
; edx lines (one byte each) are read first from the data: 0 leaves it in RAM, 4096 reads
; 128 KiB so that the written lines sit in L2 but not L1, 32 brings the 1000 bytes
; written at ofs 1 into L1. Store cost = the turn minus read_overhead.asm's 2 clocks.
;
; Model: L1 does not allocate on a write miss (P5-TIMING 9.3), so every store misses
; until its line is read; the two write buffers (9.4) drain one store per
; bus_write_clocks, so the loop settles at one store per bus_write_clocks whatever the
; stride and wherever the line is below L1. The profile takes bus_write_clocks = 10 from
; this very measurement (the seed's 8 plus the loop's 2): a store cost of 8, as the seed
; found. A store that hits L1 pairs and costs nothing: 2 a turn (the seed's "theoretical
; 0.5" is the store's half of a 2-clock pair, which the subtraction removes).
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=1 --reg edx=0
; CHECK: summary.ticks_per_iteration == 10 +- 0.01
; CHECK: summary.stalls.write_buffer == 8 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=32 --reg edx=0
; CHECK: summary.ticks_per_iteration == 10 +- 0.01
; CHECK: summary.stalls.write_buffer == 8 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=1 --reg edx=4096
; CHECK: summary.ticks_per_iteration == 10 +- 0.01
; CHECK: summary.stalls.write_buffer == 8 +- 0.01
; RUN: analyze --iterations 1000 --warmup 8 --reg ebp=1 --reg edx=32
; CHECK: summary.ticks_per_iteration == 2 +- 0.01
; CHECK: summary.stalls.write_buffer == 0 +- 0.01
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
next:   mov [esi], al
        add esi, ebp
        dec ecx
        jnz next
        ret
