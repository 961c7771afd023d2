; The warnings of docs/ci.md: two lines that look like checks but are not read.
; RUN: analyze --perfect-dcache --perfect-icache
; CHECK: summary.ticks_per_iteration == 3
; CHEKC: summary.stalls.agi == 5
; check: parameters.mode == loop
;; CHECK: summary.cycles == 1        (disabled: two semicolons)
start:  add     eax, 1
        ret
