// fatmap.txt's DrawTextureTriangle (sections 7-8, with section 15's prestep and section
// 17's clipping) in C, compiled by GCC for the Pentium: `p5sim render --triangle
// asm/triangle.c` links it with the loop and calls draw_triangle once per triangle, which
// walks the scanlines and calls the loop's `span` for each visible one. Its arithmetic
// is workloads/rasterizer.cpp's (the reference the frame is compared with): 16:16 edges,
// u and v in 16:16 down the left edge, the constant deltas from the longest scanline, the
// seed's zero-height and divide-overflow guards. Sums wrap as on the x86 (unsigned
// arithmetic); the products and quotients fit 32 bits for the guard band's corners, but
// the longest-scanline divide, 64 by 32 bits, is the seed's IDIV.
#include "span_contract.h"

// A loop's per-triangle routine (tmap_lookup's table, tmap_smc's patching), if it has one.
extern void triangle(void) __attribute__((weak));

// The contract leaves a loop every register (asm/span_contract.inc): the C code around it
// keeps its own across the call with PUSHAD and POPAD (5 clocks each, P5-TIMING 11).
#define CALL_KEEPING_REGISTERS(routine) \
  __asm__ volatile("pushal\n\tcall " #routine "\n\tpopal" : : : "memory", "cc")

typedef struct {
  int x, y, u, v;
} Vertex;

typedef struct {
  const Vertex *chain[3];
  int section, height;
  int x, x_step, u, u_step, v, v_step;
} Edge;

// The seed's shl10idiv: x * 1024 over y, as IDIV divides EDX:EAX.
static int shl10idiv(int x, int y) {
  int quotient, remainder;
  __asm__("idiv %4" : "=a"(quotient), "=d"(remainder) : "a"(x << 10), "d"(x >> 22), "rm"(y));
  return quotient;
}

static int wrapping_add(int a, int b) { return (int)((unsigned)a + (unsigned)b); }
static int wrapping_mul(int a, int b) { return (int)((unsigned)a * (unsigned)b); }

// The section from chain[section] to chain[section - 1]; 0 for zero height.
static int begin_section(Edge *e, int with_uv) {
  const Vertex *a = e->chain[e->section], *b = e->chain[e->section - 1];
  e->height = b->y - a->y;
  if (e->height == 0) return 0;
  e->x_step = (b->x - a->x) * 65536 / e->height;
  e->x = a->x * 65536;
  if (with_uv) {
    e->u_step = (b->u - a->u) * 1024 / e->height;
    e->u = a->u * 1024;
    e->v_step = (b->v - a->v) * 1024 / e->height;
    e->v = a->v * 1024;
  }
  return e->height;
}

// One scanline down; 0 when the edge has no sections left.
static int step(Edge *e, int with_uv) {
  if (--e->height <= 0) {
    if (--e->section <= 0) return 0;
    return begin_section(e, with_uv) > 0;
  }
  e->x = wrapping_add(e->x, e->x_step);
  if (with_uv) {
    e->u = wrapping_add(e->u, e->u_step);
    e->v = wrapping_add(e->v, e->v_step);
  }
  return 1;
}

// n scanlines down at once (the rows above the clip window); 0 when the edge ends.
static int skip(Edge *e, int n, int with_uv) {
  while (n >= e->height) {
    n -= e->height;
    if (--e->section <= 0 || begin_section(e, with_uv) <= 0) return 0;
  }
  e->height -= n;
  e->x = wrapping_add(e->x, wrapping_mul(n, e->x_step));
  if (with_uv) {
    e->u = wrapping_add(e->u, wrapping_mul(n, e->u_step));
    e->v = wrapping_add(e->v, wrapping_mul(n, e->v_step));
  }
  return 1;
}

void draw_triangle(void) {
  const Vertex *corners = (const Vertex *)tri_corners;
  const Vertex *v1 = &corners[0], *v2 = &corners[1], *v3 = &corners[2], *t;
  if (v1->y > v2->y) t = v1, v1 = v2, v2 = t;
  if (v1->y > v3->y) t = v1, v1 = v3, v3 = t;
  if (v2->y > v3->y) t = v2, v2 = v3, v3 = t;
  const int height = v3->y - v1->y;
  if (height == 0) return;
  const int temp = (v2->y - v1->y) * 65536 / height;
  int longest = wrapping_add(wrapping_mul(temp, v3->x - v1->x), (v1->x - v2->x) * 65536);
  if (longest == 0) return;
  Edge left, right;
  if (longest < 0) {  // the middle vertex is on the right
    right.chain[0] = v3, right.chain[1] = v2, right.chain[2] = v1, right.section = 2;
    left.chain[0] = v3, left.chain[1] = v1, left.section = 1;
    if (begin_section(&left, 1) <= 0) return;
    if (begin_section(&right, 0) <= 0) {
      --right.section;
      if (begin_section(&right, 0) <= 0) return;
    }
    if (longest > -0x1000) longest = -0x1000;  // keeps the divides below from overflowing
  } else {
    left.chain[0] = v3, left.chain[1] = v2, left.chain[2] = v1, left.section = 2;
    right.chain[0] = v3, right.chain[1] = v1, right.section = 1;
    if (begin_section(&right, 0) <= 0) return;
    if (begin_section(&left, 1) <= 0) {
      --left.section;
      if (begin_section(&left, 1) <= 0) return;
    }
    if (longest < 0x1000) longest = 0x1000;
  }
  const int step_u = shl10idiv(
      wrapping_add(wrapping_mul(temp, v3->u - v1->u), (v1->u - v2->u) * 65536), longest);
  const int step_v = shl10idiv(
      wrapping_add(wrapping_mul(temp, v3->v - v1->v), (v1->v - v2->v) * 65536), longest);
  dudx = step_u;
  dvdx = step_v;
  du = step_u >> 8;
  dv = step_v >> 8;
  texture = (const unsigned char *)TEXTURE_BASE;
  if (triangle) CALL_KEEPING_REGISTERS(triangle);

  int y = v1->y;
  if (y < clip_top) {
    if (!skip(&left, clip_top - y, 1) || !skip(&right, clip_top - y, 0)) return;
    y = clip_top;
  }
  for (;; ++y) {
    if (y >= clip_bottom) break;
    int x = left.x >> 16, width = (right.x >> 16) - (left.x >> 16);
    int u = left.u, v = left.v;
    if (tri_prestep) {
      const long long cut = left.x & 0xFFFF;  // the fraction of x the truncation dropped
      u = (int)((unsigned)u - (unsigned)(int)((long long)step_u * cut >> 16));
      v = (int)((unsigned)v - (unsigned)(int)((long long)step_v * cut >> 16));
    }
    int visible = width > 0;
    if (visible) {
      visible = y >= clip_top && y < clip_bottom;
      const int end = x + width < clip_right ? x + width : clip_right;
      if (x < clip_left) {
        u = wrapping_add(u, wrapping_mul(clip_left - x, step_u));
        v = wrapping_add(v, wrapping_mul(clip_left - x, step_v));
        x = clip_left;
      }
      width = end - x;
      visible = visible && width > 0;
    }
    if (visible) {
      span_dest = (unsigned char *)FRAME_BASE + y * frame_width + x;
      span_width = width;
      left_u = u;
      left_v = v;
      span_y = y;
      CALL_KEEPING_REGISTERS(span);
    }
    if (!step(&left, 1) || !step(&right, 0)) break;
  }
}
