// REFERENCE: 24.8
// fatmap.txt section 7's inner loop as the seed writes it in C, compiled by GCC for the
// Pentium (-march=pentium, GCC's Pentium scheduling) and, in the second render, for the
// i386 (no Pentium scheduling). The seed: "Watcom C/C++ 10.0 can't get this inner loop any
// tighter than about 10-12 clock ticks."
//
// Contract: asm/span_contract.h (the C face of asm/span_contract.inc); `span` draws one
// scanline, `start` one 320-pixel scanline for `p5sim analyze`.
//
// What GCC 12 makes of it, all data in L1 (P5-TIMING.md): 13 instructions a pixel, with
// u's step and the end pointer spilled to the stack (7 registers are not enough for it).
//   -march=pentium, 12 clocks (the model's 12.13 adds mispredicts on the way in and out):
//   GCC pairs 10 of the 13, but movzx edx, bh takes 3 clocks and pairs with nothing (3.3,
//   11), its 0F prefix's decode clock is not hidden (7.1), and the texel's address, or'ed
//   together in edx one clock before the load, costs an AGI (6.1).
//   -march=i386, 14: the same instructions in an order that leaves the RAW chain of the
//   texel address (mov esi, ecx / and / or, 3.2) in one pipe.
// The hand-written loops of section 9 run the same texels at 5 and 6 clocks.
//
// Expectations for `p5sim check`: the loop with all data in L1, then the mesh with the
// p54c-120 memory system, as compiled by default and for the i386.
// RUN: analyze --perfect-dcache
// CHECK: summary.ticks_per_iteration == 12.13 +- 0.01
// RUN: analyze --perfect-dcache --cflags "-m32 -march=i386 -O2 -ffreestanding"
// CHECK: summary.ticks_per_iteration == 14.00 +- 0.01
// RUN: render --scene mesh
// CHECK: workload.mismatched_pixels == 0
// CHECK: workload.ticks_per_pixel == 23.86 +- 0.01
// RUN: render --scene mesh --cflags "-m32 -march=i386 -O2 -ffreestanding"
// CHECK: workload.mismatched_pixels == 0
// CHECK: workload.ticks_per_pixel == 26.03 +- 0.01
#include "span_contract.h"

__attribute__((noinline)) void span(void) {
  unsigned char *dest = span_dest;
  const unsigned char *bitmap = texture;
  int width = span_width;
  int u = left_u >> 8;
  int v = left_v >> 8;
  int step_u = dudx >> 8;
  int step_v = dvdx >> 8;
  do {
    *dest++ = bitmap[(v & 0xff00) + ((u & 0xff00) >> 8)];
    u += step_u;
    v += step_v;
  } while (--width);
}

void start(void) {
  one_scanline();
  span();
  __asm__ volatile("");  // a call, not a tail jump: the loop is the last backward branch
}
