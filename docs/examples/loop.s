# The inner loop of asm/tmap_6tick.asm's shape in AT&T syntax, for GNU as.
# RUN: analyze --perfect-dcache
# CHECK: summary.ticks_per_iteration == 3 +- 0.01
        .globl start
start:  movl    $0x500000, %ebx
        movl    $0x600000, %edi
        movl    $100, %ecx
1:      movb    (%ebx), %al
        addl    %ebp, %edx
        movb    %al, (%edi)
        incl    %edi
        decl    %ecx
        jnz     1b
        ret
