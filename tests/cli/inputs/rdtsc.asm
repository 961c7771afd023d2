; reads the time-stamp counter
start:  nop
        nop
        rdtsc
        ret
