// REFERENCE: 24.8
// A span routine in C that calls its drawing loop in NASM (draw.asm): render --link.
#include "span_contract.h"  // asm/, found by render -I
void draw(unsigned char *dest, int width, int u, int v, int step_u, int step_v);
void span(void) { draw(span_dest, span_width, left_u >> 8, left_v >> 8, dudx >> 8, dvdx >> 8); }
