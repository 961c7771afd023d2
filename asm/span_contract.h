/* The span contract of `p5sim render` for a loop written in C: the variables of
   asm/span_contract.inc (what each holds is written there) as lvalues at their
   addresses, and the memory map's bases. */
#ifndef P5SIM_SPAN_CONTRACT_H
#define P5SIM_SPAN_CONTRACT_H

#define TEXTURE_BASE 0x00500000
#define FRAME_BASE 0x00600000
#define SPAN_VARS 0x004E0000
#define P5SIM_SPAN_VAR(type, offset) (*(type*)(SPAN_VARS + (offset)))

#define span_dest P5SIM_SPAN_VAR(unsigned char*, 0)
#define span_width P5SIM_SPAN_VAR(int, 4)
#define left_u P5SIM_SPAN_VAR(int, 8)
#define left_v P5SIM_SPAN_VAR(int, 12)
#define dudx P5SIM_SPAN_VAR(int, 16)
#define dvdx P5SIM_SPAN_VAR(int, 20)
#define du P5SIM_SPAN_VAR(int, 24)
#define dv P5SIM_SPAN_VAR(int, 28)
#define texture P5SIM_SPAN_VAR(const unsigned char*, 32)
#define table P5SIM_SPAN_VAR(int*, 36)
#define table_length P5SIM_SPAN_VAR(int, 40)
#define span_y P5SIM_SPAN_VAR(int, 44)
#define left_w P5SIM_SPAN_VAR(float, 48)
#define left_uw P5SIM_SPAN_VAR(float, 52)
#define left_vw P5SIM_SPAN_VAR(float, 56)
#define dwdx P5SIM_SPAN_VAR(float, 60)
#define duwdx P5SIM_SPAN_VAR(float, 64)
#define dvwdx P5SIM_SPAN_VAR(float, 68)

/* For a triangle routine (render --triangle): the corners (x, y on the screen, u, v in
   26:6) in the scene's order, the options and the clip rectangle, the frame's row. */
#define tri_corners (&P5SIM_SPAN_VAR(int, 128))
#define tri_prestep P5SIM_SPAN_VAR(int, 176)
#define clip_left P5SIM_SPAN_VAR(int, 180)
#define clip_top P5SIM_SPAN_VAR(int, 184)
#define clip_right P5SIM_SPAN_VAR(int, 188)
#define clip_bottom P5SIM_SPAN_VAR(int, 192)
#define frame_width P5SIM_SPAN_VAR(int, 196)

/* ONE_SCANLINE of span_contract.inc, for a `start` that `p5sim analyze` times: one
   320-pixel scanline from u = 16, v = 32.5 with du = 0.75, dv = 0.25 per pixel. */
static inline void one_scanline(void) {
  span_dest = (unsigned char*)FRAME_BASE;
  span_width = 320;
  left_u = 0x00100000;
  left_v = 0x00208000;
  dudx = 0x0000C000;
  dvdx = 0x00004000;
  du = 0xC0;
  dv = 0x40;
  texture = (const unsigned char*)TEXTURE_BASE;
  table = (int*)0x00700000;
  table_length = 321;
}

#endif
