// The texel-error image: a fixed logarithmic scale, so that the pictures of two loops compare.
#include <gtest/gtest.h>
#include <png.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "report/render_report.h"

namespace p5 {
namespace {

using Rgb = std::array<uint8_t, 3>;

// The picture as RGB, row by row, with its size.
struct Picture {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;
};
Picture read_rgb(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Picture p;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return p;
  image.format = PNG_FORMAT_RGB;
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  p.pixels.resize(static_cast<size_t>(p.width) * static_cast<size_t>(p.height));
  if (!png_image_finish_read(&image, nullptr, p.pixels.data(), 0, nullptr)) p = {};
  return p;
}

TEST(ErrorImage, ColoursEachPixelOnTheFixedScaleAndLeavesTheUndrawnGray) {
  const workloads::Screen screen{16, 16};
  std::vector<float> error(256, 0);
  std::vector<uint8_t> drawn(256, 1);
  const float values[] = {0.001f, 0.01f, 1, 100, 1000, 0.1f, 10};
  for (size_t i = 0; i < std::size(values); ++i) error[i] = values[i];
  drawn[7] = 0;
  char path[] = "/tmp/p5sim-error-XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  ASSERT_EQ(write_error_image(path, error, drawn, screen), "");
  const Picture p = read_rgb(path);
  std::remove(path);
  ASSERT_EQ(p.width, 16);
  ASSERT_GT(p.height, 16);  // the legend under the frame
  const Rgb blue = p.pixels[0], yellow = p.pixels[3];
  EXPECT_EQ(blue, (Rgb{0, 0, 160}));      // 0.001 clamps to the scale's low end
  EXPECT_EQ(p.pixels[1], blue);           // 0.01
  EXPECT_EQ(yellow, (Rgb{255, 255, 0}));  // 100
  EXPECT_EQ(p.pixels[4], yellow);         // 1000 clamps to the high end
  // 1 texel is the middle of the scale: red; a decade either side, halfway to each end.
  EXPECT_GE(p.pixels[2][0], 250);
  EXPECT_LE(p.pixels[2][1], 2);
  EXPECT_LE(p.pixels[2][2], 2);
  EXPECT_GT(p.pixels[5][2], 0);               // 0.1: still some blue
  EXPECT_EQ(p.pixels[5][1], 0);               // and no green
  EXPECT_GT(p.pixels[6][1], 100);             // 10: on its way to yellow
  EXPECT_EQ(p.pixels[7], (Rgb{48, 48, 48}));  // not drawn
}

}  // namespace
}  // namespace p5
