#pragma once
/// @file
/// Connective-tissue bodies (SPEC sections 5.3 and 7): a frame body whose frames come from a
/// Poisson-disk sampling of a region, with a second, denser Poisson-disk sampling for its
/// integration points, whose volumes partition the region (geometry/cell_volumes.hpp), and
/// moving least squares weights by default (shape/mls.cpp: linearly consistent on irregular
/// clouds).
///
/// Coupling by shared frames: every frame already in the model (a frame body's frame, an FEM
/// node) whose rest position lies in the region, or within `share_tolerance` of it, becomes a
/// frame of the tissue's shape function too (through Body::local_to_global), and Poisson frames
/// closer than r/2 to a shared frame are dropped. One DOF, several models adding forces to it;
/// an FEM node used so gets a free rotation (Model::rotation_locked). Models of any resolution
/// couple so with no extra step.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fascia/geometry/cell_volumes.hpp"
#include "fascia/geometry/sampling_domain.hpp"
#include "fascia/model/model.hpp"
#include "fascia/scene/scene_spec.hpp"  // kTissueTieGaugeStabilization

namespace fascia {

/// Default MLS / Wendland support radius of a tissue, in frame Poisson radii: Poisson-disk frames
/// are r to 2r apart, so 2.2 r reaches past the nearest ring of frames in every direction (the
/// patch tests of tests/tissue use it on volumes, sheets and rods; MLS grows it where needed).
inline constexpr double kTissueSupportFactor = 2.2;
/// Default integration Poisson radius, as a fraction of the frame radius.
inline constexpr double kTissuePointRadiusFactor = 1.0 / 2.5;
/// Poisson frames closer than this fraction of r to a shared frame are dropped.
inline constexpr double kTissueSharedExclusion = 0.5;
/// Default sharing tolerance, as a fraction of the frame radius.
inline constexpr double kTissueShareTolerance = 1e-3;

/// How a tissue is bound to the bodies it touches.
enum class TissueCoupling {
  /// The paper's coupling: the model's frames in the region become tissue frames. Not
  /// consistent (SPEC 6b item 4): moving least squares weights do not interpolate, and the
  /// tissue slides between the shared frames (docs/validation.md, "Coupling").
  SharedFrames,
  /// A penalty on the gap between the tissue's and the organ's displacement over the organs'
  /// surfaces in the region (builders/tissue_interface.hpp), with frames of the tissue's own.
  Penalty,
};

/// Default penalty factor: \f$\beta = \kappa M / r\f$ with M the smaller P-wave modulus of
/// the tissue and the organ and r the tissue's frame radius. The tie's compliance then adds
/// r / (kappa M) per unit area: 0.1 % of a 0.2 m layer's at r = 0.2 m (docs/validation.md).
inline constexpr double kTissuePenaltyFactor = 1000.0;

struct TissueDefinition {
  std::string name;
  SamplingDomain domain;  ///< the region to fill (its inside test and measure)
  Primitive geometry;     ///< the region's primitive (or a bounding box): Body::geometry, output surface
  double frame_radius = 0.0;           ///< r: Poisson radius of the frames (m), > 0
  std::uint64_t frame_seed = 7;
  double point_radius = 0.0;           ///< Poisson radius of the integration points; 0: r * kTissuePointRadiusFactor
  std::uint64_t point_seed = 8;
  ShapeFunctionKind shape_function = ShapeFunctionKind::Mls;  ///< Mls, Wendland or Shepard
  double support_radius = 0.0;         ///< mls, wendland (m); 0: kTissueSupportFactor * r
  int neighbours = 8;                  ///< shepard
  TissueCoupling coupling = TissueCoupling::Penalty;
  double penalty_factor = kTissuePenaltyFactor;  ///< kappa (Penalty coupling)
  bool share_frames = true;            ///< share the model's frames in the region (SharedFrames)
  double share_tolerance = 0.0;        ///< distance to the region still shared (m); 0: kTissueShareTolerance * r
  std::shared_ptr<const ConstitutiveLaw> law;
  std::optional<double> density;       ///< kg/m^3; exactly one of density, mass
  std::optional<double> mass;          ///< kg
  double gauge_stabilization = kTissueTieGaugeStabilization;  ///< 1e-7 suits SharedFrames
  CellVolumeOptions volumes;
  bool output_surface = true;          ///< the primitive's surface as the output skin (false: none)
};

/// The sampled layout of a tissue before it enters the model.
struct TissueLayout {
  std::vector<int> shared;          ///< global indices of the shared model frames
  std::vector<Vec3> frames;         ///< shape-function frames: the shared ones first, then the new
  std::vector<Vec3> points;         ///< integration points
  std::vector<double> volumes;      ///< their volumes (sum = the region's volume)
};

/// Samples the tissue (shared frames, new frames, points, volumes) against the model so far.
/// Throws std::invalid_argument on bad radii or an empty region.
TissueLayout layout_tissue(const Model& model, const TissueDefinition& definition);

/// Adds the tissue body and returns its index (see add_body). Throws std::invalid_argument on
/// bad input (the message names the body).
int add_tissue_body(Model& model, const TissueDefinition& definition);

}  // namespace fascia
