#pragma once
/// @file
/// A finite-element body: its volume mesh, formulation, per-element rest data and lumped node
/// masses. Each node is a model frame (`node_frame`); FEM forces act on the frames' translations
/// only, and the frames' rotations are locked unless a frame body uses the frame (fem_forces.hpp).

#include <memory>
#include <vector>

#include "fascia/fem/element_data.hpp"
#include "fascia/geometry/surface_mesh.hpp"
#include "fascia/mesh/volume_mesh.hpp"
#include "fascia/shape/skinning_table.hpp"

namespace fascia {

struct FemBody {
  FemFormulation formulation = FemFormulation::Corotational;
  VolumeMesh mesh;                 ///< rest nodes and connectivity (body-local node numbers)
  std::vector<int> node_frame;     ///< model frame of each node
  std::vector<FemElementData> elements;
  std::vector<double> node_mass;   ///< kg, row-sum lumped \f$\rho \int N_a\f$
  std::shared_ptr<const ConstitutiveLaw> law;
  double density = 0.0;            ///< kg/m^3
  double volume = 0.0;             ///< m^3

  ElementKind kind() const { return mesh.kind; }
  int nodes_per_element() const { return fascia::nodes_per_element(mesh.kind); }
};

/// Prepares the elements (throws std::invalid_argument naming the element when one is inverted
/// or flat). `node_frame` is left empty for the model builder.
FemBody make_fem_body(VolumeMesh mesh, FemFormulation formulation, std::shared_ptr<const ConstitutiveLaw> law,
                      double density);

/// Skinning of rest points by the shape functions of the element that contains each: entries
/// \f$(N_a, \nabla N_a, \bar l = p - X_a)\f$ on the node frames (rest orientation identity, so
/// with locked rotations \f$p = \bar p + \sum_a N_a u_a\f$). Throws std::invalid_argument for a
/// point in no element.
SkinningTable fem_skin_points(const FemBody& body, const std::vector<Vec3>& points);

/// The element of the mesh that holds each point (-1: none; within a relative 1e-9 of an
/// element counts as inside) and the point's natural coordinates in it. The first element in
/// mesh order that holds a point is chosen; a grid of element bounding boxes makes locating n
/// points cost about n + elements.
std::vector<int> locate_points(const VolumeMesh& mesh, const std::vector<Vec3>& points, std::vector<Vec3>& xi);

/// The boundary faces as an output surface over the boundary nodes, and its skinning (weight 1
/// on the node's frame, zero gradient and offset).
void fem_boundary_surface(const FemBody& body, SurfaceMesh& surface, SkinningTable& skin);

}  // namespace fascia
