#pragma once
/// @file
/// Surfaces shared by the mesh tests: the unit cube, an octahedron, an icosphere; and a
/// temporary directory for the files the tests write.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "fascia/mesh/mesh_file_error.hpp"
#include "fascia/mesh/triangle_mesh.hpp"

namespace fascia::test {

/// The cube [0, s]^3 as 12 outward triangles over 8 nodes (node 0 at the origin, 0-3 at z = 0
/// counter-clockwise seen from above, 4-7 above them).
inline TriangleMesh cube_surface(double s = 1.0) {
  TriangleMesh m;
  m.nodes = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return m;
}

/// The octahedron with vertices at +-r on the axes, outward: volume 4 r^3 / 3 exactly.
inline TriangleMesh octahedron(double r = 1.0) {
  TriangleMesh m;
  m.nodes = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

/// The icosahedron subdivided `levels` times, its nodes on the sphere of radius r about `c`.
inline TriangleMesh icosphere(int levels, double r = 1.0, const Vec3& c = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.nodes = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& x : m.nodes) x.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.nodes.push_back((m.nodes[a] + m.nodes[b]).normalized());
      return middle[key] = static_cast<int>(m.nodes.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c3] : m.triangles) {
      const int ab = mid(a, b), bc = mid(b, c3), ca = mid(c3, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c3, ca, bc}, {ab, bc, ca}});
    }
    m.triangles = std::move(finer);
  }
  for (Vec3& x : m.nodes) x = c + r * x;
  return m;
}

/// The smallest distance from `c` to the planes of the triangles (the radius of the inscribed
/// sphere of a convex surface about c).
inline double inscribed_radius(const TriangleMesh& m, const Vec3& c) {
  double r = INFINITY;
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).normalized();
    r = std::min(r, std::abs(n.dot(m.nodes[t[0]] - c)));
  }
  return r;
}

/// A fresh, empty directory under the system's temporary directory.
inline std::filesystem::path temp_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fascia_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `bytes` to dir/name and returns the path.
inline std::string write_file(const std::filesystem::path& dir, const std::string& name, const std::string& bytes) {
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

/// The message of the MeshFileError that `read` throws, "no error", or "not a MeshFileError: ...".
inline std::string mesh_error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const MeshFileError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a MeshFileError: ") + e.what();
  }
  return "no error";
}

}  // namespace fascia::test
