#include "workloads/scene.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "workloads/reference_spans.h"

namespace p5::workloads {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;

// The screen's guard band, in pixels: screen positions are clipped to it, so that a
// vertex's 16:16 edge arithmetic cannot overflow.
constexpr double kGuardBand = 1000;

// A polygon corner: camera-space position and texture position in texels, or on the
// screen, x, y, 1/z, u/z and v/z.
struct Corner {
  double x, y, z, u, v;
};

// Sutherland-Hodgman: the part of a convex polygon where inside(corner) >= 0, the corners
// on the boundary interpolated linearly.
template <typename Inside>
std::vector<Corner> clip(const std::vector<Corner>& poly, Inside inside) {
  std::vector<Corner> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Corner& p = poly[i];
    const Corner& q = poly[(i + 1) % poly.size()];
    const double dp = inside(p), dq = inside(q);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z),
                     p.u + t * (q.u - p.u), p.v + t * (q.v - p.v)});
    }
  }
  return out;
}

Vertex vertex(double x, double y, double u, double v, double inv_z = 1) {
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)),
          static_cast<int>(std::lround(u * 64)), static_cast<int>(std::lround(v * 64)), inv_z};
}

// The whole screen, its texture turned by `degrees` about the texture's centre and scaled
// so that 256 texels span the screen's height.
Scene quad(const std::string& name, double degrees, Screen screen) {
  const double c = std::cos(degrees * kDegrees), s = std::sin(degrees * kDegrees);
  const double w = screen.width, h = screen.height;
  auto corner = [&](double x, double y) {
    const double dx = (x - w / 2) * 256 / h, dy = (y - h / 2) * 256 / h;
    return vertex(x, y, 128 + c * dx - s * dy, 128 + s * dx + c * dy);
  };
  const Vertex a = corner(0, 0), b = corner(w, 0), d = corner(w, h), e = corner(0, h);
  return {name,
          "full-screen quad, texture turned " + std::to_string(static_cast<int>(degrees)) +
              " degrees",
          {{a, b, d}, {a, d, e}},
          {},
          screen};
}

Mesh cube_mesh() {
  Mesh m;
  // Each face has its own four points so that it carries the whole texture.
  static constexpr int kFaces[6][4][3] = {{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
                                          {{1, -1, 1}, {-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}},
                                          {{-1, -1, 1}, {-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}},
                                          {{1, -1, -1}, {1, -1, 1}, {1, 1, 1}, {1, 1, -1}},
                                          {{-1, -1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}},
                                          {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}}};
  static constexpr double kUv[4][2] = {{0, 0}, {255, 0}, {255, 255}, {0, 255}};
  for (const auto& face : kFaces) {
    const int base = static_cast<int>(m.points.size());
    for (int k = 0; k < 4; ++k)
      m.points.push_back(
          {double(face[k][0]), double(face[k][1]), double(face[k][2]), kUv[k][0], kUv[k][1]});
    // Counter-clockwise seen from outside, like the sphere and OBJ files.
    m.faces.push_back({base, base + 2, base + 1});
    m.faces.push_back({base, base + 3, base + 2});
  }
  return m;
}

// A sphere of 36 rings by 46 segments, about 850 of whose triangles face the camera,
// placed so small that, as in the seed's chrmface histogram (section 16), most scanlines
// are 1 or 2 pixels wide.
Mesh sphere_mesh() {
  constexpr int kRings = 36, kSegments = 46;
  Mesh m;
  for (int r = 0; r <= kRings; ++r)
    for (int s = 0; s <= kSegments; ++s) {
      const double theta = r * std::numbers::pi / kRings,
                   phi = s * 2 * std::numbers::pi / kSegments;
      m.points.push_back({std::sin(theta) * std::cos(phi), std::cos(theta),
                          std::sin(theta) * std::sin(phi), s * 255.0 / kSegments,
                          r * 255.0 / kRings});
    }
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const int a = r * (kSegments + 1) + s, b = a + 1, c = a + kSegments + 1, d = c + 1;
      if (r > 0) m.faces.push_back({a, b, d});
      if (r < kRings - 1) m.faces.push_back({a, d, c});
    }
  return m;
}

// A quad from corners a, b, c, d (counter-clockwise seen from the side it faces) carrying
// the whole texture: the seed's integer setup keeps a triangle's texture coordinates
// within a few hundred texels, so large surfaces are tiled, as games tiled them.
void add_tile(Mesh& m, const std::array<std::array<double, 3>, 4>& corners) {
  static constexpr double kUv[4][2] = {{0, 255}, {255, 255}, {255, 0}, {0, 0}};
  const int base = static_cast<int>(m.points.size());
  for (int k = 0; k < 4; ++k)
    m.points.push_back({corners[k][0], corners[k][1], corners[k][2], kUv[k][0], kUv[k][1]});
  m.faces.push_back({base, base + 1, base + 2});
  m.faces.push_back({base, base + 2, base + 3});
}

// A floor one unit below the camera, 128 units wide, from z = 1 to its far edge at z = 65
// near the horizon, in tiles 32 units across and 8 deep: long scanlines, and depth that
// changes 65-fold down the screen.
Mesh floor_mesh() {
  Mesh m;
  for (double z = 1; z < 65; z += 8)
    for (double x = -64; x < 64; x += 32)
      add_tile(m, {{{x, -1, z}, {x, -1, z + 8}, {x + 32, -1, z + 8}, {x + 32, -1, z}}});
  return m;
}

// A square corridor two units across from z = 1 to 33, seen along its axis: four walls
// in tiles 4 units deep.
Mesh tunnel_mesh() {
  Mesh m;
  // The walls' corners in the x-y plane, in order around the axis.
  static constexpr double kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (double z = 1; z < 33; z += 4)
    for (int w = 0; w < 4; ++w) {
      const auto& a = kCorners[w];
      const auto& b = kCorners[(w + 1) % 4];
      add_tile(m, {{{a[0], a[1], z}, {a[0], a[1], z + 4}, {b[0], b[1], z + 4}, {b[0], b[1], z}}});
    }
  return m;
}

// Drawn for 320x200 and scaled to the screen.
Scene random_scene(Screen screen) {
  std::mt19937 rng(1996);
  std::uniform_int_distribution<int> x(-20, 339), y(-20, 219), t(0, 255 * 64);
  Scene s{"random", "200 seeded random triangles, some partly off-screen", {}, {}, screen};
  for (int n = 0; n < 200; ++n) {
    Triangle tri;
    for (Vertex& v : tri) {
      const int vx = x(rng), vy = y(rng);
      v = {vx * screen.width / 320, vy * screen.height / 200, t(rng), t(rng)};
    }
    s.triangles.push_back(tri);
  }
  return s;
}

// True when every value is finite and within +-limit.
template <size_t N>
bool within(const std::array<double, N>& values, double limit) {
  for (double v : values)
    if (!std::isfinite(v) || std::fabs(v) > limit) return false;
  return true;
}
std::string bound(double limit) { return std::to_string(static_cast<long>(limit)); }

}  // namespace

std::vector<Triangle> project(const Mesh& m, const Placement& p, Screen screen, Culled* culled) {
  const double cx = std::cos(p.rotate_x * kDegrees), sx = std::sin(p.rotate_x * kDegrees);
  const double cy = std::cos(p.rotate_y * kDegrees), sy = std::sin(p.rotate_y * kDegrees);
  const double cz = std::cos(p.rotate_z * kDegrees), sz = std::sin(p.rotate_z * kDegrees);
  // y = +-1 at z = 1 spans the screen's rows.
  const double focal = screen.height / 2.0, centre_x = screen.width / 2.0,
               centre_y = screen.height / 2.0;
  Culled counts;
  std::vector<Corner> camera;
  for (const Mesh::Point& q : m.points) {
    double y = q.y * cx - q.z * sx, z = q.y * sx + q.z * cx, x = q.x;
    const double x2 = x * cy + z * sy;
    z = -x * sy + z * cy;
    x = x2 * cz - y * sz;
    y = x2 * sz + y * cz;
    camera.push_back({x, y, z + p.distance, q.u, q.v});
  }
  std::vector<Triangle> out;
  for (const auto& f : m.faces) {
    const Corner& a = camera[static_cast<size_t>(f[0])];
    const Corner& b = camera[static_cast<size_t>(f[1])];
    const Corner& c = camera[static_cast<size_t>(f[2])];
    if (a.z < kNearPlane && b.z < kNearPlane && c.z < kNearPlane) {
      ++counts.behind_camera;
      continue;
    }
    // Back faces are not drawn: faces wind counter-clockwise seen from outside (the OBJ
    // convention), so a face whose normal points away from the camera is hidden.
    const double e1[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
    const double e2[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
    if (n[0] * a.x + n[1] * a.y + n[2] * a.z >= 0) {
      ++counts.back_faces;
      continue;
    }
    // The part in front of the near plane, clipped in camera space where u and v are
    // linear; then its screen image within the guard band (so that its corners fit the
    // 16:16 arithmetic), clipped where 1/z, u/z and v/z are linear: a corner made there
    // gets the u and v of the surface at that point.
    std::vector<Corner> poly = clip({a, b, c}, [](const Corner& k) { return k.z - kNearPlane; });
    for (Corner& k : poly)
      k = {centre_x + focal * k.x / k.z, centre_y - focal * k.y / k.z, 1 / k.z, k.u / k.z,
           k.v / k.z};
    poly = clip(poly, [](const Corner& k) { return k.x + kGuardBand; });
    poly = clip(poly, [&](const Corner& k) { return screen.width + kGuardBand - k.x; });
    poly = clip(poly, [](const Corner& k) { return k.y + kGuardBand; });
    poly = clip(poly, [&](const Corner& k) { return screen.height + kGuardBand - k.y; });
    if (poly.size() < 3) {
      ++counts.off_screen;
      continue;
    }
    // The screen corner's z holds 1/z, its u and v hold u/z and v/z.
    auto screen_vertex = [](const Corner& k) {
      return vertex(k.x, k.y, k.u / k.z, k.v / k.z, k.z);
    };
    const Vertex first = screen_vertex(poly[0]);
    for (size_t k = 1; k + 1 < poly.size(); ++k)
      out.push_back({first, screen_vertex(poly[k]), screen_vertex(poly[k + 1])});
  }
  if (culled) *culled = counts;
  return out;
}

std::vector<std::string> scene_names() {
  return {"quad0", "quad45", "quad90", "cube", "near_cube", "mesh", "floor", "tunnel", "random"};
}

std::optional<Placement> builtin_placement(const std::string& name) {
  if (name == "cube") return Placement{30, 40, 10, 4};
  if (name == "near_cube") return Placement{30, 40, 10, 2.2};
  if (name == "mesh") return Placement{20, 30, 0, 2.5};
  if (name == "floor" || name == "tunnel") return Placement{0, 0, 0, 0};
  return std::nullopt;
}

std::optional<Scene> builtin_scene(const std::string& name,
                                   const std::optional<Placement>& placement, Screen screen) {
  if (name == "quad0") return quad(name, 0, screen);
  if (name == "quad45") return quad(name, 45, screen);
  if (name == "quad90") return quad(name, 90, screen);
  // A placement given replaces the one the description names.
  auto projected = [&](const Mesh& m, std::string description) {
    if (placement) {
      std::ostringstream d;
      d << (name == "cube" || name == "near_cube" ? "a cube"
            : name == "mesh"                      ? "a sphere of small triangles"
                                                  : "the " + name)
        << " turned " << placement->rotate_x << "/" << placement->rotate_y << "/"
        << placement->rotate_z << " degrees at distance " << placement->distance;
      description = d.str();
    }
    Scene s{name, std::move(description), {}, {}, screen};
    s.triangles = project(m, placement.value_or(*builtin_placement(name)), screen, &s.culled);
    return s;
  };
  if (name == "cube")
    return projected(cube_mesh(), "a cube turned 30/40/10 degrees, its 3 visible faces");
  if (name == "near_cube")
    return projected(cube_mesh(),
                     "the cube turned 30/40/10 degrees close to the camera, at distance 2.2");
  if (name == "floor") return projected(floor_mesh(), "a textured floor receding to the horizon");
  if (name == "tunnel") return projected(tunnel_mesh(), "a square corridor seen along its axis");
  if (name == "mesh")
    return projected(
        sphere_mesh(),
        "a sphere showing about 850 small triangles; most scanlines are 1 or 2 pixels");
  if (name == "random") return random_scene(screen);
  return std::nullopt;
}

std::variant<Mesh, std::string> load_obj(const std::string& path, size_t max_faces) {
  std::ifstream f(path);
  if (!f) return path + ": cannot read the file";
  Mesh m;
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<double, 2>> texcoords;
  int line_no = 0;
  auto error = [&](const std::string& what) {
    return path + ":" + std::to_string(line_no) + ": " + what;
  };
  // Resolves a 1-based (or negative, relative) OBJ index into a table of `count`.
  auto resolve = [](long i, size_t count) -> long {
    return i < 0 ? static_cast<long>(count) + i : i - 1;
  };
  auto too_many = [&](const char* what, size_t limit) {
    return error("more than " + std::to_string(limit) + " " + what +
                 " (a limit: raise it with --max-faces)");
  };
  for (std::string line; std::getline(f, line);) {
    ++line_no;
    std::istringstream s(line);
    std::string kind;
    if (!(s >> kind) || kind[0] == '#') continue;
    if (kind == "v") {
      std::array<double, 3> p{};
      if (!(s >> p[0] >> p[1] >> p[2])) return error("'v' needs three numbers");
      if (!within(p, kMaxCoordinate))
        return error("'v' coordinates must be finite and within +-" + bound(kMaxCoordinate));
      if (positions.size() == 3 * max_faces)
        return too_many("vertices (3 per face)", 3 * max_faces);
      positions.push_back(p);
    } else if (kind == "vt") {
      std::array<double, 2> t{};
      if (!(s >> t[0] >> t[1])) return error("'vt' needs two numbers");
      if (!within(t, kMaxTexcoord))
        return error("'vt' coordinates must be finite and within +-" + bound(kMaxTexcoord));
      if (texcoords.size() == 3 * max_faces)
        return too_many("texture coordinates (3 per face)", 3 * max_faces);
      texcoords.push_back(t);
    } else if (kind == "f") {
      std::vector<int> corners;
      for (std::string token; s >> token;) {
        if (m.faces.size() + corners.size() >= max_faces + 2) return too_many("faces", max_faces);
        long vi = 0, ti = 0;
        char slash = 0;
        std::istringstream ts(token);
        if (!(ts >> vi)) return error("bad face corner '" + token + "'");
        if (ts >> slash && slash == '/' && ts.peek() != '/') ts >> ti;
        const long v = resolve(vi, positions.size());
        if (v < 0 || v >= static_cast<long>(positions.size()))
          return error("face refers to vertex " + std::to_string(vi) + " of " +
                       std::to_string(positions.size()));
        if (ti == 0) return error("face corner '" + token + "' has no texture coordinate (vt)");
        const long t = resolve(ti, texcoords.size());
        if (t < 0 || t >= static_cast<long>(texcoords.size()))
          return error("face refers to texture coordinate " + std::to_string(ti) + " of " +
                       std::to_string(texcoords.size()));
        const auto& p = positions[static_cast<size_t>(v)];
        const auto& tc = texcoords[static_cast<size_t>(t)];
        // OBJ texture coordinates run 0..1 with v upwards; texels run 0..256 downwards.
        m.points.push_back({p[0], p[1], p[2], tc[0] * 256, (1 - tc[1]) * 256});
        corners.push_back(static_cast<int>(m.points.size()) - 1);
      }
      if (corners.size() < 3) return error("a face needs at least three corners");
      for (size_t k = 1; k + 1 < corners.size(); ++k)
        m.faces.push_back({corners[0], corners[k], corners[k + 1]});
    }
  }
  if (m.faces.empty()) return path + ": no faces";
  return m;
}

}  // namespace p5::workloads
