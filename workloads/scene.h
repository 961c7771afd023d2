#pragma once
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "workloads/rasterizer.h"

namespace p5::workloads {

using Triangle = std::array<Vertex, 3>;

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
// The camera is at the origin looking along +z, x to the right and y up.
struct Placement {
  double rotate_x = 0, rotate_y = 0, rotate_z = 0;
  double distance = 3;
};

// Camera-space z of the near plane: the parts of faces nearer than it are clipped away.
inline constexpr double kNearPlane = 0.1;
// Bounds of OBJ input, so that every later figure fits the rasterizer's integers: |x|, |y|,
// |z| of a vertex and |--distance| at most kMaxCoordinate, texture coordinates (1 = the
// texture's width) at most kMaxTexcoord, rotations within +-kMaxDegrees.
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr double kMaxTexcoord = 1e3;
inline constexpr double kMaxDegrees = 360;

// The faces project() left out, by reason.
struct Culled {
  int back_faces = 0;     // facing away from the camera
  int behind_camera = 0;  // wholly nearer than the near plane
  int off_screen = 0;     // wholly outside the guard band around the screen
};

// A named, deterministic set of screen-space triangles with 26:6 texture coordinates.
struct Scene {
  std::string name;
  std::string description;
  std::vector<Triangle> triangles;
  Culled culled;  // a projected scene's faces left out
  Screen screen;  // the screen it was made for
};

// Projects onto the screen (focal length chosen so that y = +-1 at distance 1 spans the
// screen height), rounding to whole pixels and 26:6 texels. Faces turned away from the
// camera (wound clockwise as seen) are left out; the others are clipped to the near plane
// in camera space and to a guard band around the screen, and become fans.
std::vector<Triangle> project(const Mesh& m, const Placement& p, Screen screen = {},
                              Culled* culled = nullptr);

// The built-in scenes: quad0, quad45, quad90 (a full-screen quad with its texture rotated;
// at 90 the texture is walked vertically), cube, near_cube (the cube close to the camera),
// mesh (about 850 small visible triangles, most scanlines 1-2 pixels wide), floor (a
// floor receding to the horizon), tunnel (a square corridor seen along its axis), random
// (seeded triangles). Back faces are culled. All but the quads and random are meshes:
// `placement` replaces where they sit (builtin_placement is theirs, none for the scenes
// made on the screen). Every scene fills `screen` as it fills 320x200.
std::vector<std::string> scene_names();
std::optional<Scene> builtin_scene(const std::string& name,
                                   const std::optional<Placement>& placement = std::nullopt,
                                   Screen screen = {});
std::optional<Placement> builtin_placement(const std::string& name);

// A Wavefront OBJ file (v, vt, f; polygons triangulated as fans). Coordinates must be
// finite and within the bounds above; at most max_faces triangles, and 3 * max_faces each
// of v and vt lines, so that a hostile file cannot take the host's memory. Errors name the
// file and line: "file:12: face refers to vertex 9 of 8".
inline constexpr size_t kDefaultMaxFaces = 100'000;
std::variant<Mesh, std::string> load_obj(const std::string& path,
                                         size_t max_faces = kDefaultMaxFaces);

}  // namespace p5::workloads
