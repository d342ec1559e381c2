#include "fascia/builders/tissue_builder.hpp"

#include <cmath>
#include <stdexcept>

#include "fascia/geometry/poisson_disk.hpp"
#include "fascia/geometry/quadrature.hpp"
#include "fascia/geometry/surface_mesh.hpp"
#include "fascia/builders/body_builder.hpp"
#include "fascia/builders/tissue_interface.hpp"
#include "fascia/shape/bucket_grid.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {

namespace {

std::vector<int> shared_frames(const Model& model, const TissueDefinition& def) {
  std::vector<int> shared;
  if (!def.share_frames || def.coupling != TissueCoupling::SharedFrames) return shared;
  const double tol = def.share_tolerance > 0.0 ? def.share_tolerance : kTissueShareTolerance * def.frame_radius;
  for (int f = 0; f < model.frame_count(); ++f) {
    const Vec3& x = model.rest_position[f];
    if (near_domain(def.domain, x, tol)) shared.push_back(f);
  }
  return shared;
}

void check_definition(const TissueDefinition& def) {
  if (!(def.frame_radius > 0.0) || !std::isfinite(def.frame_radius)) throw std::invalid_argument("the frames' poisson_radius must be positive");
  if (def.point_radius < 0.0 || !std::isfinite(def.point_radius)) throw std::invalid_argument("the integration poisson_radius must be positive");
  if (def.point_radius > def.frame_radius) throw std::invalid_argument("the integration poisson_radius must not exceed the frames' poisson_radius");
  if (def.density.has_value() == def.mass.has_value()) throw std::invalid_argument("give exactly one of density and mass");
  if (!def.law) throw std::invalid_argument("no material law");
}

std::shared_ptr<const ShapeFunction> tissue_shape(const TissueDefinition& def, const std::vector<Vec3>& frames) {
  RadialOptions options;
  options.support_radius = def.support_radius > 0.0 ? def.support_radius : kTissueSupportFactor * def.frame_radius;
  options.neighbours = std::min<int>(def.neighbours, static_cast<int>(frames.size()));
  if (def.shape_function == ShapeFunctionKind::Mls) return make_mls(frames, options);
  if (def.shape_function == ShapeFunctionKind::Wendland) return make_wendland(frames, options);
  if (def.shape_function == ShapeFunctionKind::Shepard) return make_shepard(frames, options);
  throw std::invalid_argument(std::string("shape_function ") + to_string(def.shape_function) +
                              " is not available for tissue (mls, wendland, shepard)");
}

/// The output surface: the primitive's surface on a grid of about the frame spacing.
SurfaceMesh tissue_surface(const TissueDefinition& def) {
  const int dim = dimension(def.geometry);
  std::array<int, 3> count = {1, 1, 1};
  for (int a = 0; a < dim; ++a) count[static_cast<size_t>(a)] = 2;
  const FrameGrid probe = grid_for(def.geometry, count);
  for (int a = 0; a < dim; ++a)
    count[static_cast<size_t>(a)] = std::max(2, static_cast<int>(std::lround(probe.length[a] / def.frame_radius)) + 1);
  return surface_mesh(def.geometry, grid_for(def.geometry, count), 1);
}

InterfaceOptions interface_options(const TissueDefinition& def) {
  if (!(def.penalty_factor > 0.0) || !std::isfinite(def.penalty_factor)) throw std::invalid_argument("the coupling's penalty factor must be positive");
  InterfaceOptions options;
  options.penalty_factor = def.penalty_factor;
  options.length = def.frame_radius;
  options.tolerance = def.share_tolerance > 0.0 ? def.share_tolerance : kTissueShareTolerance * def.frame_radius;
  return options;
}

}  // namespace

TissueLayout layout_tissue(const Model& model, const TissueDefinition& def) {
  check_definition(def);
  TissueLayout layout;
  layout.shared = shared_frames(model, def);
  for (int f : layout.shared) layout.frames.push_back(model.rest_position[f]);

  const std::vector<Vec3> sampled = poisson_disk_sample(def.domain, {def.frame_radius, def.frame_seed});
  if (layout.shared.empty()) {
    layout.frames.insert(layout.frames.end(), sampled.begin(), sampled.end());
  } else {
    const BucketGrid shared(layout.frames, def.frame_radius);
    std::vector<int> near;
    for (const Vec3& x : sampled) {
      shared.within(x, kTissueSharedExclusion * def.frame_radius, near);
      if (near.empty()) layout.frames.push_back(x);
    }
  }
  const double point_radius = def.point_radius > 0.0 ? def.point_radius : kTissuePointRadiusFactor * def.frame_radius;
  layout.points = poisson_disk_sample(def.domain, {point_radius, def.point_seed});
  layout.volumes = voronoi_cell_volumes(def.domain, layout.points, point_radius, def.volumes);
  return layout;
}

int add_tissue_body(Model& model, const TissueDefinition& def) {
  try {
    const TissueLayout layout = layout_tissue(model, def);
    BodyDefinition body;
    body.name = def.name;
    body.geometry = def.geometry;
    body.frame_positions = layout.frames;
    body.existing_frames.assign(layout.frames.size(), -1);
    body.frame_orientations.assign(layout.frames.size(), Quat::Identity());
    for (size_t k = 0; k < layout.shared.size(); ++k) {
      body.existing_frames[k] = layout.shared[k];
      body.frame_orientations[k] = model.rest_orientation[static_cast<size_t>(layout.shared[k])];
    }
    body.shape = tissue_shape(def, layout.frames);
    double total = 0.0;
    for (size_t s = 0; s < layout.points.size(); ++s) {
      body.points.push_back({layout.points[s], layout.volumes[s], -1});
      total += layout.volumes[s];
    }
    body.law = def.law;
    body.density = def.density ? *def.density : *def.mass / total;
    body.gauge_stabilization = def.gauge_stabilization;
    if (def.output_surface) body.surface = tissue_surface(def);
    const int index = add_body(model, body);
    if (def.coupling == TissueCoupling::Penalty) add_tissue_interface(model, index, def.domain, interface_options(def));
    return index;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("tissue '" + def.name + "': " + e.what());
  }
}

}  // namespace fascia
