// libFuzzer harness: what `fascia check SCENE` does (apps/fascia/main.cpp): load_scene, then
// build_model, then the figures print_model reports. Expected answers to a bad scene: SceneError,
// std::invalid_argument (MeshFileError, the validation of meshes and shapes) and std::domain_error
// (a degenerate shell triangle, an inverted element); anything else is a finding.
//
// Harness-side limit: the loader has no size limits yet, so a few bytes can ask for a model of
// billions of frames or points (hours and gigabytes: not a finding for this harness, reported in
// docs/reliability.md). Scenes whose estimated model exceeds the budget below are loaded but not
// built (small enough to build in well under a second under the sanitizers on one core).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <variant>

#include "fascia/geometry/primitive.hpp"
#include "fascia/mesh/mesh_file.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr double kMaxFrames = 216;      // per body
constexpr double kMaxPoints = 2000;     // integration points (or Poisson-disk samples) per body
constexpr double kMaxElements = 1000;   // FEM / shell elements per body
constexpr double kMaxBodies = 6;
constexpr std::uintmax_t kMaxMeshFileBytes = 64 * 1024;

/// A mesh file the model may read: a small regular file (not /dev/zero, a FIFO or a big mesh).
bool small_file(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return true;
  if (!std::filesystem::is_regular_file(path, ec) || ec) return false;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  return !ec && bytes <= kMaxMeshFileBytes;
}

double grid_product(const std::array<int, 3>& g) {
  return std::max(g[0], 1) * double(std::max(g[1], 1)) * std::max(g[2], 1);
}

/// Whether building the model of `spec` stays within the budget (estimated from the spec).
bool within_budget(const fascia::SceneSpec& spec) {
  if (spec.bodies.size() > kMaxBodies) return false;
  // The span of all bodies (tissue regions lie between or inside them), for Poisson-disk counts.
  fascia::Vec3 lo = fascia::Vec3::Constant(INFINITY), hi = fascia::Vec3::Constant(-INFINITY);
  for (const fascia::BodySpec& b : spec.bodies) {
    if (!small_file(b.mesh.file) || !small_file(b.tissue.region_mesh.file)) return false;
    if (!b.mesh.file.empty() || !b.tissue.region_mesh.file.empty()) {
      try {  // the box of a mesh-file body, as build_model will compute it
        const std::string& file = b.mesh.file.empty() ? b.tissue.region_mesh.file : b.mesh.file;
        const double unit = b.mesh.file.empty() ? b.tissue.region_mesh.unit : b.mesh.unit;
        const fascia::BoundingBox box = fascia::bounding_box(fascia::read_surface_mesh(file, unit));
        lo = lo.cwiseMin(box.min);
        hi = hi.cwiseMax(box.max);
      } catch (const std::invalid_argument&) {
      }
    }
    fascia::Vec3 blo, bhi;
    fascia::bounding_box(b.geometry, blo, bhi);
    lo = lo.cwiseMin(blo);
    hi = hi.cwiseMax(bhi);
  }
  const fascia::Vec3 span = (hi - lo).cwiseMax(1e-300);
  if (!span.allFinite()) return spec.bodies.empty();
  for (const fascia::BodySpec& b : spec.bodies) {
    const double frames = b.frames.explicit_list ? double(b.frames.positions.size()) : grid_product(b.frames.grid);
    if (frames > kMaxFrames) return false;
    const int per_cell = std::max(b.integration.per_cell, 1);
    const double thin = std::max(b.integration.through_thickness, 1) *
                        double(std::max(b.integration.section_rings, 1) * std::max(b.integration.section_angles, 1));
    const double points = (b.frames.explicit_list ? 64.0 : frames) * std::pow(per_cell, 3) * thin;
    if (points > kMaxPoints) return false;
    if (grid_product(b.mesh.grid) * 6 > kMaxElements) return false;
    if (b.model == fascia::BodyModel::Tissue) {
      const double r = b.tissue.point_radius > 0 ? b.tissue.point_radius : b.tissue.frame_radius / 2.5;
      if (!(r > 0) || span[0] / r * (span[1] / r) * (span[2] / r) > kMaxPoints) return false;
    }
    if (b.shape_function == fascia::ShapeFunctionKind::Shepard && b.neighbours > kMaxFrames) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fascia_fuzz::text_of(data, size);
  try {
    const fascia::SceneSpec spec = fascia::load_scene_from_string(text, FASCIA_SOURCE_DIR "/examples/fuzz.yaml");
    if (!within_budget(spec)) return 0;
    const fascia::Model model = fascia::build_model(spec);
    // What print_model reports.
    std::size_t sum = 0;
    for (const fascia::Body& b : model.bodies) {
      sum += static_cast<std::size_t>(b.frame_count) + b.points.size();
      sum += static_cast<std::size_t>(model.reported_dof_count(static_cast<int>(&b - model.bodies.data())));
    }
    for (const fascia::Constraint& c : model.constraints) sum += c.frames.size() + static_cast<std::size_t>(c.body);
    if (sum == 0 && model.bodies.size() > 1000000) std::abort();  // keeps the loop
  } catch (const fascia::SceneError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::domain_error&) {
  }
  return 0;
}
