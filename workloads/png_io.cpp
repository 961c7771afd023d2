#include "workloads/png_io.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <string>

namespace p5::workloads {
namespace {

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

// libpng prints its errors and warnings to stderr unless given handlers: these keep them
// for the caller's one error, and return to the setjmp as libpng requires.
struct PngMessages {
  std::string error, warning;  // the first of each
};
void on_png_error(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  if (m->error.empty()) m->error = message;
  png_longjmp(png, 1);
}
void on_png_warning(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  if (m->warning.empty()) m->warning = message;
}
// "corrupt PNG data (libpng: IDAT: invalid chunk type)"
std::string failure(const std::string& what, const PngMessages& m) {
  const std::string& why = m.error.empty() ? m.warning : m.error;
  return why.empty() ? what : what + " (libpng: " + why + ")";
}

// Why the image is not a texture, from its header; empty when it is one.
std::string texture_header_problem(png_structp png, png_infop info) {
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  if (w != 256 || h != 256)
    return "must be 256x256, is " + std::to_string(w) + "x" + std::to_string(h);
  if (depth != 8 || (type != PNG_COLOR_TYPE_GRAY && type != PNG_COLOR_TYPE_PALETTE))
    return "must be 8-bit grayscale or 8-bit paletted";
  return {};
}

}  // namespace

Palette gray_palette() {
  Palette p;
  for (int i = 0; i < 256; ++i) p[static_cast<size_t>(i)] = {uint8_t(i), uint8_t(i), uint8_t(i)};
  return p;
}

std::variant<PalettedTexture, std::string> read_texture_png(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) return path + ": cannot read the file";
  png_byte header[8];
  if (std::fread(header, 1, 8, f.get()) != 8 || png_sig_cmp(header, 0, 8))
    return path + ": not a PNG file";
  PngMessages messages;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &messages, on_png_error, on_png_warning);
  if (!png) return path + ": cannot read the PNG (libpng could not start)";
  png_infop info = png_create_info_struct(png);
  // libpng reports errors by longjmp, which skips the destructors of what was made after
  // the setjmp: every object with one that lives across a libpng call is made before it
  // (and not changed after it), and libpng's are freed below.
  PalettedTexture out{Texture{}, gray_palette()};
  std::vector<png_bytep> rows(256);
  for (int y = 0; y < 256; ++y)
    rows[static_cast<size_t>(y)] = &out.texture.texels[static_cast<size_t>(y * 256)];
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return path + ": " + failure("corrupt PNG data", messages);
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  if (const std::string problem = texture_header_problem(png, info); !problem.empty()) {
    png_destroy_read_struct(&png, &info, nullptr);
    return path + ": " + problem;
  }
  if (png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE) {
    png_colorp colors = nullptr;
    int count = 0;
    png_get_PLTE(png, info, &colors, &count);
    for (int i = 0; i < count && i < 256; ++i)
      out.palette[static_cast<size_t>(i)] = {colors[i].red, colors[i].green, colors[i].blue};
  }
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

std::string write_indexed_png(const std::string& path, int width, int height,
                              const std::vector<uint8_t>& pixels, const Palette& palette) {
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) return path + ": cannot write the file";
  PngMessages messages;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &messages, on_png_error, on_png_warning);
  if (!png) return path + ": cannot write the PNG (libpng could not start)";
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return path + ": " + failure("writing the PNG failed", messages);
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_color colors[256];
  for (int i = 0; i < 256; ++i)
    colors[i] = {palette[static_cast<size_t>(i)][0], palette[static_cast<size_t>(i)][1],
                 palette[static_cast<size_t>(i)][2]};
  png_set_PLTE(png, info, colors, 256);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(&pixels[static_cast<size_t>(y * width)]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace p5::workloads
