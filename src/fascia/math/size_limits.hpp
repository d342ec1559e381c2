#pragma once
/// @file
/// Upper bounds on every count that a scene file or a mesh file can ask for, checked before
/// anything of that size is allocated (docs/scene-format.md "Size limits"). They are generous
/// for real use (a few million frames, points, nodes or elements: more than a direct solve on a
/// workstation can take) and keep a typing error (`grid: [100000, 100000, 100000]`, a gmsh block
/// header announcing 5e8 nodes) from running for minutes and then failing with std::bad_alloc.
/// Products of counts are formed in 64-bit arithmetic and saturate (no overflow).
///
/// The memory estimates in the messages are rough orders of magnitude (bytes per item below),
/// meant to tell a typo from a scene that is merely big.
///
/// Tissue sampling has its own cap (kMaxPoissonSamples, geometry/poisson_disk.hpp).

#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

namespace fascia {

/// Frames of one body: a frame grid's product, or the length of an explicit list.
inline constexpr std::int64_t kMaxFramesPerBody = 2'000'000;
/// Frames of all bodies of a scene given by grids or lists (frame bodies, FEM and shell grid
/// nodes): keeps the model's int frame indices far from overflow.
inline constexpr std::int64_t kMaxFramesPerScene = 8'000'000;
/// Integration points of one body (points per cell times cells, times the points through a
/// sheet's thickness or over a rod's section).
inline constexpr std::int64_t kMaxIntegrationPointsPerBody = 10'000'000;
/// Points per axis point over a rod's cross-section ring (`integration: section_angles`).
inline constexpr int kMaxSectionAngles = 360;
/// Nodes of one mesh (an FEM or shell grid, or a mesh file's node count, in all its blocks).
inline constexpr std::int64_t kMaxMeshNodes = 4'000'000;
/// Elements of one mesh (an FEM grid's tetrahedra or hexahedra, a shell grid's triangles, or a
/// mesh file's element / cell count, in all its blocks, whatever their type).
inline constexpr std::int64_t kMaxMeshElements = 8'000'000;
/// Integers of a VTK cell list (the CELLS / POLYGONS size, the connectivity array).
inline constexpr std::int64_t kMaxMeshConnectivity = 64'000'000;
/// Bytes of a scene file: YAML parsing costs about 1 kB of memory and tens of microseconds per
/// byte-sized item, so a 120 MB scene (1.7 million probes) would parse for minutes before any
/// other limit is reached. 64 MiB hold about a million listed frames or probes.
inline constexpr std::int64_t kMaxSceneFileBytes = 64LL << 20;
/// Probes of one scene.
inline constexpr std::int64_t kMaxProbes = 100'000;

/// Rough memory per item, for the estimates in the messages (bytes).
inline constexpr double kBytesPerFrame = 4096.0;   ///< DOF, matrix blocks with its neighbours
inline constexpr double kBytesPerPoint = 1024.0;   ///< skinning table of an integration point
inline constexpr double kBytesPerNode = 1024.0;    ///< a mesh node (a frame of the model)
inline constexpr double kBytesPerElement = 512.0;  ///< connectivity and rest data of an element
inline constexpr double kBytesPerProbe = 1024.0;   ///< skinning and per-step output of a probe
inline constexpr double kBytesPerInteger = 8.0;    ///< a connectivity entry as read

/// a * b, or INT64_MAX when it overflows (a, b >= 0).
inline std::int64_t saturating_product(std::int64_t a, std::int64_t b) {
  std::int64_t out = 0;
  if (__builtin_mul_overflow(a, b, &out)) return std::numeric_limits<std::int64_t>::max();
  return out;
}

/// "about 3.2 GB" for a byte count.
inline std::string approximate_bytes(double bytes) {
  static constexpr const char* kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  std::ostringstream s;
  s.precision(3);
  if (bytes >= 1000.0) {  // beyond exabytes: in bytes, as a power of ten
    s << "about " << bytes * 1e18 << " B";
  } else {
    s << "about " << bytes << " " << kUnits[u];
  }
  return s.str();
}

/// True if `count` exceeds `limit`; then `message` says what was asked, the estimated memory and
/// the limit: "asks for 1000000000000000 frames (about 4.1e+18 B of memory); the limit is 2000000
/// frames per body".
inline bool exceeds_size_limit(std::int64_t count, std::int64_t limit, const std::string& what,
                               double bytes_each, const std::string& per, std::string& message) {
  if (count <= limit) return false;
  const bool saturated = count == std::numeric_limits<std::int64_t>::max();
  message = "asks for " + std::string(saturated ? "more than 9.2e18" : std::to_string(count)) + " " +
            what + " (" + approximate_bytes(static_cast<double>(count) * bytes_each) +
            " of memory); the limit is " + std::to_string(limit) + " " + what + per;
  return true;
}

}  // namespace fascia
