start:  nop
        hlt
