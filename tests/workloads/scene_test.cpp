// Scenes, textures and the OBJ loader.
#include "workloads/scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <unistd.h>

#include "workloads/textures.h"

namespace p5::workloads {
namespace {

std::map<int, int> width_histogram(const Scene& s) {
  std::map<int, int> h;
  for (const Triangle& t : s.triangles) draw_texture_triangle(t, {}, [&](const Span& sp) { ++h[sp.width]; });
  return h;
}

TEST(Scenes, EveryBuiltinSceneIsDeterministicAndDrawsPixels) {
  for (const std::string& name : scene_names()) {
    auto a = builtin_scene(name), b = builtin_scene(name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->triangles.size(), b->triangles.size());
    for (size_t i = 0; i < a->triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(a->triangles[i][k].x, b->triangles[i][k].x);
        EXPECT_EQ(a->triangles[i][k].u, b->triangles[i][k].u);
      }
    EXPECT_FALSE(width_histogram(*a).empty()) << name;
  }
  EXPECT_FALSE(builtin_scene("teapot").has_value());
}

TEST(Scenes, TheDenseMeshIsMostlyOneAndTwoPixelScanlines) {
  const Scene mesh = *builtin_scene("mesh");
  EXPECT_GT(mesh.triangles.size(), 800u);  // about 850 facing the camera
  EXPECT_LT(mesh.triangles.size(), 900u);
  const auto h = width_histogram(mesh);
  int total = 0, narrow = 0;
  for (const auto& [width, n] : h) {
    total += n;
    if (width <= 2) narrow += n;
  }
  // Section 16's histogram: widths 1 and 2 are the most frequent, and common.
  for (const auto& [width, n] : h) {
    if (width > 2) EXPECT_LT(n, std::min(h.at(1), h.at(2))) << "width " << width;
  }
  EXPECT_GT(narrow * 10, total * 4) << narrow << " of " << total;
}

TEST(Scenes, TheNinetyDegreeQuadWalksTheTextureVertically) {
  const Scene q0 = *builtin_scene("quad0"), q90 = *builtin_scene("quad90");
  Span s0{}, s90{};
  draw_texture_triangle(q0.triangles[0], {}, [&](const Span& s) { s0 = s; });
  draw_texture_triangle(q90.triangles[0], {}, [&](const Span& s) { s90 = s; });
  EXPECT_GT(std::abs(s0.dudx), 60000);  // 1.28 texels per pixel along u
  EXPECT_LT(std::abs(s0.dvdx), 1000);
  EXPECT_LT(std::abs(s90.dudx), 1000);
  EXPECT_GT(std::abs(s90.dvdx), 60000);  // along v: 256 bytes per step
}

TEST(Textures, ProceduralTexturesHaveTheirPatterns) {
  const Texture x = *builtin_texture("xor");
  EXPECT_EQ(x.at(3, 5), 3 ^ 5);
  const Texture c = *builtin_texture("checker");
  EXPECT_NE(c.at(0, 0), c.at(8, 0));
  EXPECT_EQ(c.at(0, 0), c.at(8, 8));
  EXPECT_TRUE(builtin_texture("noise").has_value());
  EXPECT_FALSE(builtin_texture("marble").has_value());
}

std::string write_temp(const std::string& text) {
  char path[] = "/tmp/p5sim-obj-XXXXXX.obj";
  int fd = mkstemps(path, 4);
  EXPECT_GE(fd, 0);
  close(fd);
  std::ofstream(path) << text;
  return path;
}

TEST(ObjLoader, TriangulatesPolygonsAndProjectsThem) {
  const std::string path = write_temp(
      "# a square\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 4/4 3/3 2/2 1/1\n");  // facing the camera
  auto r = load_obj(path);
  std::remove(path.c_str());
  ASSERT_TRUE(std::holds_alternative<Mesh>(r)) << std::get<std::string>(r);
  const Mesh& m = std::get<Mesh>(r);
  EXPECT_EQ(m.faces.size(), 2u);
  const auto tris = project(m, {0, 0, 0, 2});
  ASSERT_EQ(tris.size(), 2u);
  EXPECT_EQ(tris[0][0].x, 160 - 50);  // x = -1 at distance 2, focal 100
  EXPECT_EQ(tris[0][0].y, 100 - 50);  // y = +1 is up
  EXPECT_EQ(tris[0][0].v, 0);         // OBJ v = 1 is the texture's top row
  // The same square seen from behind is culled.
  Mesh back = m;
  for (auto& f : back.faces) std::swap(f[1], f[2]);
  EXPECT_TRUE(project(back, {0, 0, 0, 2}).empty());
}

TEST(ObjLoader, ErrorsNameTheFileAndLine) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2/1 3/1\n", ":4: face refers to vertex 3 of 2"},
      {"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", ":4: face corner '1' has no texture coordinate (vt)"},
      {"v 0 0\n", ":1: 'v' needs three numbers"},
      {"v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1\n", ":5: a face needs at least three corners"},
      {"v 0 0 0\n", ": no faces"},
  };
  for (const Case& c : cases) {
    const std::string path = write_temp(c.text);
    auto r = load_obj(path);
    std::remove(path.c_str());
    ASSERT_TRUE(std::holds_alternative<std::string>(r)) << c.text;
    EXPECT_EQ(std::get<std::string>(r), path + c.message);
  }
}

}  // namespace
}  // namespace p5::workloads
