#pragma once
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "workloads/rasterizer.h"

namespace p5::workloads {

using Triangle = std::array<Vertex, 3>;

// A named, deterministic set of screen-space triangles with 26:6 texture coordinates.
struct Scene {
  std::string name;
  std::string description;
  std::vector<Triangle> triangles;
};

// A model in 3-D, texture coordinates in texels (0..256).
struct Mesh {
  struct Point {
    double x, y, z;
    double u, v;
  };
  std::vector<Point> points;
  std::vector<std::array<int, 3>> faces;  // indices into points
};

// Where a mesh sits before the planar projection xs = D*x/z (the seed's section on
// perspective): rotated about X, then Y, then Z (degrees), then moved `distance` along Z.
struct Placement {
  double rotate_x = 0, rotate_y = 0, rotate_z = 0;
  double distance = 3;
};

// Projects onto the 320x200 screen (focal length chosen so that y = +-1 at distance 1
// spans the screen height), rounding to whole pixels and 26:6 texels; faces turned away
// from the camera (wound clockwise as seen) are left out.
std::vector<Triangle> project(const Mesh& m, const Placement& p);

// The built-in scenes: quad0, quad45, quad90 (a full-screen quad with its texture rotated;
// at 90 the texture is walked vertically), cube, mesh (about 850 small visible triangles,
// most scanlines 1-2 pixels wide), random (seeded triangles). Back faces are culled.
std::vector<std::string> scene_names();
std::optional<Scene> builtin_scene(const std::string& name);

// A Wavefront OBJ file (v, vt, f; polygons triangulated as fans). Errors name the file and
// line: "file:12: face refers to vertex 9 of 8".
std::variant<Mesh, std::string> load_obj(const std::string& path);

}  // namespace p5::workloads
