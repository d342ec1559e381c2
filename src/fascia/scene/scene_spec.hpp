#pragma once
/// @file
/// SceneSpec: the plain, validated content of a scene file (docs/scene-format.md). Every value
/// has been checked and converted to SI units by the loader; `SourceLocation`s remember where
/// each item came from, so later errors (a region that selects nothing) can still name the file,
/// line and key.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fascia/geometry/primitive.hpp"
#include "fascia/math/enum_names.hpp"
#include "fascia/math/types.hpp"
#include "fascia/model/item_kinds.hpp"
#include "fascia/model/solver_options.hpp"
#include "fascia/shape/shape_function.hpp"

namespace fascia {

/// Where a value was written: file, 1-based line and the key path (e.g. "bodies[0].material").
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string key;
  /// "file:line: key" for error messages.
  std::string str() const;
};

struct MaterialSpec {
  std::string law = "stvk";
  double young = 0.0;    ///< Pa, > 0
  double poisson = 0.0;  ///< in (-1, 0.5)
};

/// Frames either on a regular grid spanning the body's bounding box, or listed explicitly.
struct FramesSpec {
  std::array<int, 3> grid = {0, 0, 0};  ///< frames per axis (sheet: 2 used, rod: 1 used)
  bool explicit_list = false;
  std::vector<Vec3> positions;          ///< explicit list: positions
  std::vector<Quat> orientations;       ///< explicit list: orientations (identity if not given)
};

/// Largest Gauss-Legendre order through a thickness or over a section's rings.
inline constexpr int kMaxThinRuleOrder = 10;

struct IntegrationSpec {
  int per_cell = 2;  ///< Gauss points per axis in each grid cell, >= 1
  /// Sheets: Gauss-Legendre points through the thickness under each mid-surface point, in
  /// [1, kMaxThinRuleOrder]; 0 = on the mid-surface only (the paper).
  int through_thickness = 0;
  /// Rods: rings of points over the circular cross-section around each axis point, in
  /// [1, kMaxThinRuleOrder]; 0 = on the axis only (the paper).
  int section_rings = 0;
  int section_angles = 4;  ///< rods: points per ring, >= 3
};

/// The mesh of an FEM body (model fem_tet / fem_hex): a structured grid over the geometry, or a
/// volume mesh file (.msh, .vtk, .vtu: mesh/mesh_file.hpp).
struct FemMeshSpec {
  std::array<int, 3> grid = {0, 0, 0};  ///< elements per axis of the bounding box (grid meshes)
  std::string file;                     ///< absolute path of a .msh, .vtk or .vtu file (empty: grid)
  double unit = 1.0;                    ///< metres per length unit of the file
  SourceLocation where;
};

/// Default gauge stabilisation of a tissue tied by a penalty (coupling: penalty). The tie sees the
/// frames' rotations through its lever arms, and at 1e-7 Newton crawls along the gauge modes or
/// stalls: the one-material stack takes 7 (hex) and 43 (tet) iterations, the hanging block and
/// the liver's ligament stop. At 1e-5 the stack takes 3 and 2, and every coupled example
/// converges; the stack's force moves by 7e-9 (relative) from 1e-7 to 1e-3 (docs/validation.md,
/// "Coupling").
inline constexpr double kTissueTieGaugeStabilization = 1e-5;

/// A connective-tissue body (model tissue, docs/scene-format.md "Connective tissue"): frames and
/// integration points by Poisson-disk sampling of the region (BodySpec::geometry), coupled to
/// earlier bodies by sharing their frames in the region.
struct TissueSpec {
  double frame_radius = 0.0;     ///< frames.poisson_radius (m), > 0
  int frame_seed = 7;            ///< frames.seed
  double point_radius = 0.0;     ///< integration.poisson_radius (m), < frame_radius; 0: frame_radius / 2.5
  int point_seed = 8;            ///< integration.seed
  bool penalty_coupling = true;   ///< coupling: penalty (the default) | shared_frames
  double penalty_factor = 1000.0; ///< penalty_factor (coupling: penalty)
  bool share_frames = true;      ///< share: true | false
  double share_tolerance = 0.0;  ///< share_tolerance (m); 0: 1e-3 frame_radius
  /// `region: {between: {bodies: [a, b], distance: d}}`: the gap between two earlier bodies
  /// (geometry/gap_region.hpp); then BodySpec::geometry is unused until build_model sets it.
  bool between = false;
  std::array<std::string, 2> between_bodies;
  /// Whether each body is meshed from a file (shell: its triangles, FEM: its boundary surface):
  /// distances to that surface, not to the body's primitive.
  std::array<bool, 2> between_meshed = {false, false};
  double between_distance = 0.0;  ///< m, > 0
  /// `region: {mesh: {file: path, unit: mm}}`: a closed triangle surface (empty file: not used);
  /// then BodySpec::geometry is unused until build_model sets it (the mesh's bounding box).
  FemMeshSpec region_mesh;
};

/// `model:` of a body: frames (the paper's frame body), fem_tet / fem_hex (finite elements),
/// tissue (connective tissue), shell (thin triangles).
enum class BodyModel { Frames, FemTet, FemHex, Tissue, Shell };

/// The scene file's word for each model.
inline constexpr EnumNames<BodyModel, 5> kBodyModelNames = {{
    {BodyModel::Frames, "frames"},
    {BodyModel::FemTet, "fem_tet"},
    {BodyModel::FemHex, "fem_hex"},
    {BodyModel::Tissue, "tissue"},
    {BodyModel::Shell, "shell"},
}};

constexpr const char* to_string(BodyModel model) { return name_in(kBodyModelNames, model); }

/// True for fem_tet and fem_hex.
constexpr bool is_fem(BodyModel model) { return model == BodyModel::FemTet || model == BodyModel::FemHex; }

struct BodySpec {
  std::string name;
  BodyModel model = BodyModel::Frames;
  double thickness = 0.0;        ///< shell: thickness (m), > 0
  std::string formulation = "corotational";  ///< FEM and shell: corotational | stvk
  FemMeshSpec mesh;                          ///< FEM only
  Primitive geometry;  ///< FEM with a mesh file: the mesh's bounding box (set by build_model)
  FramesSpec frames;
  IntegrationSpec integration;
  TissueSpec tissue;  ///< tissue only (its region is `geometry`)
  ShapeFunctionKind shape_function = ShapeFunctionKind::Trilinear;  ///< tissue default: Mls
  int neighbours = 8;                        ///< shepard: k nearest frames
  double support_radius = 0.0;               ///< wendland, mls: radius in m; 0 = automatic
  MaterialSpec material;
  std::optional<double> mass;     ///< kg, > 0
  std::optional<double> density;  ///< kg/m^3, > 0 (exactly one of mass / density)
  /// Relative factor of the gauge-mode stabilisation (forces/gauge_stabilization.hpp), in [0, 1].
  double gauge_stabilization = 1e-7;
  /// Poisson modes of enhanced assumed strain in each integration cell (forces/enhanced_strain.hpp);
  /// volumes (box, cylinder) only.
  bool enhanced_strain = true;
  SourceLocation where;
};

/// A region of rest space that selects frames (those inside, boundary included).
struct RegionSpec {
  enum class Kind { Box, Sphere, All } kind = Kind::Box;
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
  SourceLocation where;
  /// A region of kind All.
  static RegionSpec all() {
    RegionSpec r;
    r.kind = Kind::All;
    return r;
  }
};

struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::Fix;
  std::string body;
  RegionSpec region;
  /// Which of the 6 DOF (x, y, z, rx, ry, rz) the constraint prescribes. `fix: all` sets all six;
  /// `translate` with `dofs: [x]` sets only x; `rotate` sets all six.
  std::array<bool, 6> dofs = {true, true, true, true, true, true};
  Vec3 translation = Vec3::Zero();        ///< translate: total displacement (m)
  Vec3 axis = Vec3::UnitX();              ///< rotate: unit axis
  double angle = 0.0;                     ///< rotate: total angle (rad)
  Vec3 center = Vec3::Zero();             ///< rotate: centre (m)
  std::optional<double> duration;         ///< dynamics: ramp time (s); default: whole run
  SourceLocation where;
};

struct LoadSpec {
  LoadKind kind = LoadKind::RegionForce;
  std::string body;
  /// RegionForce: total force spread equally over the frames inside; Pressure, BodyForce: the
  /// part of the body loaded (default `all`, so a LoadSpec built in code loads the whole body).
  RegionSpec region = RegionSpec::all();
  Vec3 point = Vec3::Zero();  ///< PointForce: material point (rest position)
  Vec3 force = Vec3::Zero();  ///< N
  /// Pressure: Pa on the body's surface inside `region` (`all` when the scene gives none), a
  /// dead load (builders/distributed_loads.hpp): shells along each triangle's rest normal, FEM and
  /// frame volumes against the outward normal, frame sheets along the surface normal.
  double pressure = 0.0;
  /// BodyForce: N/m^3 over the body's volume inside `region` (`all` when the scene gives none).
  Vec3 force_density = Vec3::Zero();
  SourceLocation where;
  SourceLocation value_where;  ///< Pressure, BodyForce: the `pressure` / `force_density` value
};

struct ProbeSpec {
  ProbeKind kind = ProbeKind::Point;
  std::string name;
  std::string body;
  Vec3 position = Vec3::Zero();  ///< material point, or the rest position near which the frame is
  SourceLocation where;
};

/// `solver:` (docs/scene-format.md): the model's solver options, typed by the loader, and where
/// the block was written.
struct SolverSpec : SolverOptions {
  SourceLocation where;
};

struct SceneSpec {
  std::string file;                ///< absolute path of the scene file
  Vec3 gravity = Vec3::Zero();     ///< m/s^2
  double length_unit = 1.0;        ///< metres per scene length unit (units: m | cm | mm)
  std::vector<BodySpec> bodies;
  std::vector<ConstraintSpec> constraints;
  std::vector<LoadSpec> loads;
  std::vector<ProbeSpec> probes;
  SolverSpec solver;
};

}  // namespace fascia
