#include "workloads/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

namespace p5::workloads {
namespace {

std::string temp_path(const char* suffix) {
  std::string path = std::string("/tmp/p5sim-png-XXXXXX") + suffix;
  int fd = mkstemps(path.data(), static_cast<int>(std::strlen(suffix)));
  EXPECT_GE(fd, 0);
  close(fd);
  return path;
}

TEST(Png, APalettedTextureRoundTrips) {
  std::vector<uint8_t> pixels(256 * 256);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>(i * 7 + (i >> 8));
  Palette pal = gray_palette();
  pal[3] = {200, 10, 20};
  const std::string path = temp_path(".png");
  ASSERT_EQ(write_indexed_png(path, 256, 256, pixels, pal), "");
  auto r = read_texture_png(path);
  std::remove(path.c_str());
  ASSERT_TRUE(std::holds_alternative<PalettedTexture>(r)) << std::get<std::string>(r);
  EXPECT_EQ(std::get<PalettedTexture>(r).texture.texels, pixels);
  EXPECT_EQ(std::get<PalettedTexture>(r).palette[3], (std::array<uint8_t, 3>{200, 10, 20}));
}

TEST(Png, WrongSizesAndNonPngFilesAreErrors) {
  const std::string small = temp_path(".png");
  ASSERT_EQ(write_indexed_png(small, 320, 200, std::vector<uint8_t>(320 * 200), gray_palette()),
            "");
  auto r = read_texture_png(small);
  std::remove(small.c_str());
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r), small + ": must be 256x256, is 320x200");

  const std::string text = temp_path(".png");
  std::ofstream(text) << "not a picture";
  auto t = read_texture_png(text);
  std::remove(text.c_str());
  ASSERT_TRUE(std::holds_alternative<std::string>(t));
  EXPECT_EQ(std::get<std::string>(t), text + ": not a PNG file");
  EXPECT_EQ(std::get<std::string>(read_texture_png("/nonexistent.png")),
            "/nonexistent.png: cannot read the file");
}

TEST(Png, ACorruptFileIsOneErrorAndLibpngPrintsNothing) {
  const std::string path = temp_path(".png");
  ASSERT_EQ(write_indexed_png(path, 256, 256, std::vector<uint8_t>(256 * 256, 7), gray_palette()),
            "");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  bytes[idat + 3] = '[';  // "IDA[": not a chunk type
  std::ofstream(path, std::ios::binary) << bytes;
  testing::internal::CaptureStderr();
  auto r = read_texture_png(path);
  const std::string printed = testing::internal::GetCapturedStderr();
  std::remove(path.c_str());
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r).rfind(path + ": corrupt PNG data (libpng: ", 0), 0u)
      << std::get<std::string>(r);
  EXPECT_EQ(printed, "");
}

// A fuzz finding: the image data fails its checksum while the rows are being read, after
// the texture was made (the loader then leaked it, the longjmp skipping its destructor).
TEST(Png, ACorruptImageBodyIsOneError) {
  const std::string path =
      std::string(P5SIM_SOURCE_DIR) + "/tests/workloads/inputs/corrupt_image_data.png";
  auto r = read_texture_png(path);
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r),
            path + ": corrupt PNG data (libpng: IDAT: incorrect data check)");
}

}  // namespace
}  // namespace p5::workloads
