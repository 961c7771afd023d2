// Scenes, textures and the OBJ loader.
#include "workloads/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

#include "workloads/textures.h"

namespace p5::workloads {
namespace {

std::map<int, int> width_histogram(const Scene& s) {
  std::map<int, int> h;
  for (const Triangle& t : s.triangles)
    draw_texture_triangle(t, {}, [&](const Span& sp) { ++h[sp.width]; });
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

uint64_t pixels_drawn(const Scene& s) {
  RasterOptions o;
  o.clip_to(s.screen);
  uint64_t n = 0;
  for (const Triangle& t : s.triangles)
    draw_texture_triangle(t, o, [&](const Span& sp) { n += static_cast<uint64_t>(sp.width); });
  return n;
}

TEST(Scenes, EveryBuiltinSceneFillsABiggerScreenAsItFills320x200) {
  const Screen twice{640, 400};
  for (const std::string& name : scene_names()) {
    const Scene small = *builtin_scene(name), big = *builtin_scene(name, std::nullopt, twice);
    EXPECT_EQ(small.screen, Screen{});
    EXPECT_EQ(big.screen, twice);
    EXPECT_EQ(big.triangles.size(), small.triangles.size()) << name;
    // Twice the width and height: four times the pixels, give or take the edges' rounding.
    const double ratio =
        static_cast<double>(pixels_drawn(big)) / static_cast<double>(pixels_drawn(small));
    EXPECT_NEAR(ratio, 4, 0.15) << name;
    // And the same texture positions at the corners that are on the screen: the picture is
    // scaled, not moved (off the screen the guard band, as wide at both sizes, clips
    // elsewhere).
    for (size_t i = 0; i < small.triangles.size(); ++i) {
      const Triangle& s = small.triangles[i];
      if (!std::all_of(s.begin(), s.end(), [](const Vertex& v) {
            return v.x >= 0 && v.x <= 320 && v.y >= 0 && v.y <= 200;
          }))
        continue;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(big.triangles[i][k].x, 2 * s[k].x, 2) << name;
        EXPECT_NEAR(big.triangles[i][k].y, 2 * s[k].y, 2) << name;
        EXPECT_NEAR(big.triangles[i][k].u, s[k].u, 64 * 2) << name;
      }
    }
  }
  const Scene quad = *builtin_scene("quad0", std::nullopt, {1024, 768});
  EXPECT_EQ(pixels_drawn(quad), 1024u * 768u);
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
    if (width > 2) {
      EXPECT_LT(n, std::min(h.at(1), h.at(2))) << "width " << width;
    }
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
  const std::string path =
      write_temp("# a square\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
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

// Loading `text` fails with the file's path followed by `message`.
void expect_obj_error(const std::string& text, const std::string& message) {
  const std::string path = write_temp(text);
  auto r = load_obj(path);
  std::remove(path.c_str());
  ASSERT_TRUE(std::holds_alternative<std::string>(r)) << text;
  EXPECT_EQ(std::get<std::string>(r), path + message);
}

TEST(ObjLoader, ErrorsNameTheFileAndLine) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2/1 3/1\n", ":4: face refers to vertex 3 of 2"},
      {"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
       ":4: face corner '1' has no texture coordinate (vt)"},
      {"v 0 0\n", ":1: 'v' needs three numbers"},
      {"v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1\n", ":5: a face needs at least three corners"},
      {"v 0 0 0\n", ": no faces"},
  };
  for (const Case& c : cases) expect_obj_error(c.text, c.message);
}

TEST(ObjLoader, CoordinatesMustBeFiniteAndBounded) {
  const char* faces = "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  struct Case {
    std::string text;
    const char* message;
  } cases[] = {
      {std::string("v 1e300 0 3\nv 1 0 3\nv 0 1 3\n") + faces,
       ":1: 'v' coordinates must be finite and within +-1000000"},
      {std::string("v 0 0 3\nv 1 0 3\nv 0 -2000000 3\n") + faces,
       ":3: 'v' coordinates must be finite and within +-1000000"},
      {"v 0 0 3\nv 1 0 3\nv 0 1 3\nvt 0 0\nvt 1e300 1e300\n",
       ":5: 'vt' coordinates must be finite and within +-1000"},
  };
  for (const Case& c : cases) expect_obj_error(c.text, c.message);
}

// A triangle facing the camera (clockwise on the screen) at z = z0, z1, z2.
Mesh facing_triangle(double z0, double z1, double z2) {
  Mesh m;
  m.points = {{-1, 1, z0, 0, 0}, {1, 1, z1, 255, 0}, {0, -1, z2, 128, 255}};
  m.faces = {{0, 1, 2}};
  return m;
}

TEST(Projection, FacesBehindTheCameraAreNotDrawn) {
  Culled culled;
  EXPECT_TRUE(project(facing_triangle(-3, -3, -3), {0, 0, 0, 0}, {}, &culled).empty());
  EXPECT_EQ(culled.behind_camera, 1);
  EXPECT_EQ(culled.back_faces, 0);
  // Moved past the camera by a negative distance, as --distance -5 does.
  EXPECT_TRUE(project(facing_triangle(0, 0, 0), {0, 0, 0, -5}, {}, &culled).empty());
  EXPECT_EQ(culled.behind_camera, 1);
}

TEST(Projection, AFaceCrossingTheNearPlaneIsClippedToIt) {
  Culled culled;
  // One corner behind the camera: the part in front is drawn, no corner pinned to the
  // near plane's screen-filling image.
  const auto tris = project(facing_triangle(-3, 3, 3), {0, 0, 0, 0}, {}, &culled);
  ASSERT_FALSE(tris.empty());
  EXPECT_EQ(culled.behind_camera, 0);
  for (const Triangle& t : tris)
    for (const Vertex& v : t) {
      EXPECT_GE(v.x, -1000);
      EXPECT_LE(v.x, 1320);
      EXPECT_GE(v.y, -1000);
      EXPECT_LE(v.y, 1200);
    }
  // Pinned to z = 0.01, the corner behind made the triangle cover the whole screen.
  uint64_t pixels = 0;
  for (const Triangle& t : tris)
    draw_texture_triangle(t, {}, [&](const Span& s) { pixels += s.width; });
  EXPECT_GT(pixels, 0u);
  EXPECT_LT(pixels, 64000u / 2);
}

TEST(Projection, BackFacesAreCountedAsCulled) {
  Mesh m = facing_triangle(3, 3, 3);
  std::swap(m.faces[0][1], m.faces[0][2]);
  Culled culled;
  EXPECT_TRUE(project(m, {0, 0, 0, 0}, {}, &culled).empty());
  EXPECT_EQ(culled.back_faces, 1);
}

TEST(Projection, AHugeFaceIsClippedToTheGuardBandAndDrawsTheScreen) {
  Mesh m;
  m.points = {{-1e5, -1e5, 0, 0, 0}, {0, 1e5, 0, 0, 255}, {1e5, -1e5, 0, 255, 0}};
  m.faces = {{0, 1, 2}};
  const auto tris = project(m, {0, 0, 0, 3});
  ASSERT_FALSE(tris.empty());
  uint64_t pixels = 0;
  for (const Triangle& t : tris) {
    for (const Vertex& v : t) EXPECT_LE(std::abs(v.x) + std::abs(v.y), 3000);
    draw_texture_triangle(t, {}, [&](const Span& s) { pixels += s.width; });
  }
  EXPECT_EQ(pixels, 64000u);
}

TEST(Projection, VerticesKeepTheirDepth) {
  const auto tris = project(facing_triangle(2, 4, 5), {0, 0, 0, 0});
  ASSERT_EQ(tris.size(), 1u);
  std::multiset<double> inv_z;
  for (const Vertex& v : tris[0]) inv_z.insert(v.inv_z);
  EXPECT_EQ(inv_z, (std::multiset<double>{1.0 / 5, 1.0 / 4, 1.0 / 2}));
  const Scene quad = *builtin_scene("quad45");
  for (const Vertex& v : quad.triangles[0]) EXPECT_EQ(v.inv_z, 1);
}

// A floor (y = -1) wider than the guard band, u = 64 x: a corner made on the band's edge
// gets the u of the floor point seen there, not the screen-linear mix of its edge's ends.
TEST(Projection, ACornerMadeAtTheGuardBandHasTheSurfacesTexturePosition) {
  Mesh m;
  m.points = {{-100, -1, 1, -6400, 0}, {0, -1, 50, 0, 0}, {100, -1, 1, 6400, 0}};
  m.faces = {{0, 1, 2}};
  const auto tris = project(m, {0, 0, 0, 0});
  ASSERT_FALSE(tris.empty());
  int checked = 0;
  for (const Triangle& t : tris)
    for (const Vertex& v : t) {
      // On the band's left edge, where it cuts the face's edge from (x, z) = (-100, 1) to
      // (0, 50), not the near one at z = 1.
      if (v.x != -1000 || v.inv_z == 1) continue;
      // The floor point seen there: x / z = (v.x - 160) / 100 and x = -100 + k (z - 1).
      const double slope = (v.x - 160) / 100.0, k = 100.0 / 49, z = (-100 - k) / (slope - k);
      EXPECT_NEAR(v.inv_z, 1 / z, 1e-9);
      EXPECT_NEAR(v.u / 64.0, 64 * slope * z, 1.0 / 64);
      ++checked;
    }
  EXPECT_GT(checked, 0);
}

// The perspective scenes: long scanlines over a depth that changes many times over.
TEST(Scenes, TheFloorRecedesToTheHorizonOnLongScanlines) {
  const Scene floor = *builtin_scene("floor");
  double nearest = 0, farthest = 1;
  for (const Triangle& t : floor.triangles)
    for (const Vertex& v : t) {
      nearest = std::max(nearest, v.inv_z);
      farthest = std::min(farthest, v.inv_z);
    }
  EXPECT_GT(nearest / farthest, 30);
  std::map<int, int> rows;  // pixels drawn per row
  for (const Triangle& t : floor.triangles)
    draw_texture_triangle(t, {}, [&](const Span& sp) { rows[sp.y] += sp.width; });
  EXPECT_EQ(rows.rbegin()->second, Screen{}.width);  // the nearest row is all floor
  EXPECT_LE(rows.begin()->first, 102);               // the far edge lies at the horizon
  EXPECT_TRUE(rows.count(99) == 0);                  // nothing above it
}

TEST(Scenes, TheTunnelAndTheNearCubeHaveDepth) {
  for (const char* name : {"tunnel", "near_cube"}) {
    const Scene s = *builtin_scene(name);
    double nearest = 0, farthest = 1e9;
    for (const Triangle& t : s.triangles)
      for (const Vertex& v : t) {
        nearest = std::max(nearest, v.inv_z);
        farthest = std::min(farthest, v.inv_z);
      }
    EXPECT_GT(nearest / farthest, 2) << name;
  }
  const Scene tunnel = *builtin_scene("tunnel");
  EXPECT_EQ(tunnel.triangles.size(), 64u);  // every wall tile faces the camera
}

TEST(Scenes, TheMeshScenesTakeAPlacementAndTheScreenScenesNone) {
  EXPECT_FALSE(builtin_placement("quad0"));
  EXPECT_FALSE(builtin_placement("random"));
  ASSERT_TRUE(builtin_placement("cube"));
  const Scene near = *builtin_scene("cube", Placement{30, 40, 10, 3});
  const Scene usual = *builtin_scene("cube");
  EXPECT_EQ(usual.triangles.size(), near.triangles.size());
  EXPECT_NE(usual.triangles[0][0].x, near.triangles[0][0].x);
  EXPECT_EQ(builtin_scene("cube", builtin_placement("cube"))->triangles[0][0].x,
            usual.triangles[0][0].x);
}

}  // namespace
}  // namespace p5::workloads
