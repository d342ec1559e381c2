#pragma once
/// @file
/// The Model: everything that does not change while simulating (MuJoCo's mjModel). Built once
/// by `build_model` from a SceneSpec, then const and safe to share between threads.
///
/// DOF layout: frame i owns generalised DOF [6 i, 6 i + 6): translation (x, y, z) then a world
/// rotation-vector increment (rx, ry, rz).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fascia/fem/fem_body.hpp"
#include "fascia/geometry/primitive.hpp"
#include "fascia/geometry/surface_mesh.hpp"
#include "fascia/material/constitutive_law.hpp"
#include "fascia/shape/skinning_table.hpp"
#include "fascia/model/item_kinds.hpp"
#include "fascia/model/solver_options.hpp"
#include "fascia/model/strain_cells.hpp"
#include "fascia/shape/frame_grid.hpp"
#include "fascia/shape/shape_function.hpp"

namespace fascia {

struct ShellBody;  // shell/shell_body.hpp

/// A body: a range of the model's frames and its integration points (frame-based bodies), or
/// the frames of an FEM mesh's nodes (`fem` set, `points` empty; see fem/fem_body.hpp).
struct Body {
  std::string name;
  int first_frame = 0;
  int frame_count = 0;
  Primitive geometry;
  std::optional<FrameGrid> grid;  ///< when the frames lie on a regular grid
  std::string shape_function;
  std::shared_ptr<const ShapeFunction> shape;  ///< maps rest points to the body's frames
  std::vector<int> local_to_global;  ///< shape-function frame index -> model frame (-1: dropped)
  std::shared_ptr<const ConstitutiveLaw> law;
  double density = 0.0;           ///< kg/m^3
  /// Relative factor of the gauge-mode stabilisation (forces/gauge_stabilization.hpp); 0 = off.
  double gauge_stabilization = 1e-7;
  double characteristic_length = 1.0;  ///< bounding-box diagonal (m), scales torques in norms
  IntegrationTable points;        ///< integration points (global frame indices)
  /// Cells of the points with enhanced-strain Poisson modes (forces/enhanced_strain.hpp); empty: none.
  StrainCells strain_cells;
  SurfaceMesh surface;            ///< output skin (rest positions)
  SkinningTable surface_skin;     ///< skinning of surface.points
  /// FEM bodies (model fem_tet / fem_hex): mesh, elements, node frames; null for frame bodies.
  std::shared_ptr<const FemBody> fem;
  /// Shell bodies (model shell): triangles acting on the 6 DOF of their node frames; null otherwise.
  std::shared_ptr<const ShellBody> shell;
};

/// The body's rest volume (m^3): the FEM mesh's volume, a shell's area x thickness, else the sum
/// of the integration point volumes. Its mass is volume_of(body) * body.density.
double volume_of(const Body& body);

/// Constraint on the DOF of a set of frames, ramped by a factor t in [0, 1].
struct Constraint {
  ConstraintKind kind = ConstraintKind::Fix;
  int body = 0;
  std::vector<int> frames;                 ///< global frame indices
  std::array<bool, 6> dofs = {true, true, true, true, true, true};
  Vec3 translation = Vec3::Zero();
  Vec3 axis = Vec3::UnitX();
  double angle = 0.0;
  Vec3 center = Vec3::Zero();
  double duration = 0.0;                   ///< dynamics ramp time (s); <= 0: the whole run
  /// Per frame of `frames`, the rotations (rx, ry, rz) held beside `dofs` because the constrained
  /// translations imply them (builders/implied_rotations.hpp); empty: none.
  std::vector<std::array<bool, 3>> held_rotations;

  /// Whether the constraint prescribes DOF d (0 to 5) of its k-th frame.
  bool holds(std::size_t k, int d) const {
    return dofs[static_cast<std::size_t>(d)] ||
           (d >= 3 && !held_rotations.empty() && held_rotations[k][static_cast<std::size_t>(d - 3)]);
  }
};

/// A force at a material point (the point's skinning in `point`, one entry).
struct PointForce {
  SkinningTable point;
  Vec3 force = Vec3::Zero();
};

/// A force on a frame's origin (region loads are spread equally over the region's frames).
struct FrameForce {
  int frame = 0;
  Vec3 force = Vec3::Zero();
};

/// Mass properties that integration points lend to a frame (SPEC section 5, lumped "as a rigid
/// body would"): \f$m_i = \sum_s w_{is} m_s\f$, first moment \f$c_i = \sum_s w_{is} m_s \bar l_{is}\f$
/// and inertia \f$J_i = \sum_s w_{is} m_s (|\bar l_{is}|^2 I - \bar l_{is} \bar l_{is}^T)\f$, in the
/// frame's rest coordinates.
struct FrameInertia {
  double mass = 0.0;
  Vec3 first_moment = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

struct Probe {
  ProbeKind kind = ProbeKind::Point;
  std::string name;
  int body = 0;
  int frame = -1;        ///< Frame probes
  SkinningTable point;   ///< Point probes (one point)
};

/// A tissue tied to the organs it touches by a penalty on the gap between the two displacement
/// fields (builders/tissue_interface.hpp): quadrature points on the organs' surfaces where they meet
/// the tissue's region, each skinned twice, by the tissue and by its organ.
struct TissueInterface {
  int tissue = 0;                 ///< the tissue body
  SkinningTable tissue_side;      ///< the points skinned by the tissue's frames
  SkinningTable organ_side;       ///< the same points skinned by their organ
  std::vector<int> organ;         ///< per point: the organ body
  std::vector<double> area;       ///< per point: its quadrature weight (m^2)
  std::vector<double> stiffness;  ///< per point: \f$\beta\f$ (Pa/m), the penalty per unit area and gap

  int size() const { return static_cast<int>(area.size()); }
};

/// Springs from material points to target positions, added and moved while the simulation runs
/// (a mouse or a haptic device grabbing an organ: sim/session.hpp). Spring k pulls the material
/// point skinned by `points` entry k (rest position `points.rest_position[k]`) towards
/// `target[k]` with \f$\tfrac12 k |x(p) - t|^2\f$. Empty in a model built from a scene.
struct GrabSprings {
  SkinningTable points;
  std::vector<Vec3> target;       ///< per spring: where it pulls (m)
  std::vector<double> stiffness;  ///< per spring: N/m

  int size() const { return static_cast<int>(target.size()); }
};

/// What one of the scene's `loads` became in the model: the ranges of Model::point_forces and
/// Model::frame_forces it added (a pressure or a body force spreads over many entries).
struct SceneLoad {
  LoadKind kind = LoadKind::RegionForce;
  int first_point_force = 0, point_force_count = 0;
  int first_frame_force = 0, frame_force_count = 0;
};

struct Model {
  std::vector<Vec3> rest_position;     ///< \f$\bar x_i\f$
  std::vector<Quat> rest_orientation;  ///< \f$\bar R_i\f$
  std::vector<int> frame_body;         ///< body of each frame
  std::vector<Body> bodies;
  std::vector<FrameInertia> frame_inertia;  ///< per frame
  Vec3 gravity = Vec3::Zero();
  std::vector<Constraint> constraints;
  std::vector<PointForce> point_forces;
  std::vector<FrameForce> frame_forces;
  std::vector<Probe> probes;
  std::vector<TissueInterface> interfaces;
  std::vector<SceneLoad> scene_loads;  ///< one per scene load, in the scene's order
  GrabSprings grabs;
  SolverOptions solver;
  std::string scene_file;

  int frame_count() const { return static_cast<int>(rest_position.size()); }
  int dof_count() const { return kFrameDofs * frame_count(); }
  /// Largest characteristic length of the bodies (m).
  double characteristic_length() const;
  /// DOF a user counts: 3 per FEM node (its rotation is locked), 6 per frame (summary.json).
  int reported_dof_count() const;
  int reported_dof_count(int body) const;
  /// True for FEM node frames that no frame body uses: their rotation DOF are always prescribed.
  bool rotation_locked(int frame) const;
};

}  // namespace fascia
