#pragma once
/// @file
/// A shell body (model shell): a triangulated mid-surface whose nodes are model frames with all
/// six DOF (the rotations carry bending and drilling), corotational DKT/CST triangles
/// (shell_element.hpp), thickness, material, density and lumped node masses.

#include <array>
#include <vector>

#include "fascia/shell/shell_element.hpp"
#include "fascia/shell/shell_mesh.hpp"

namespace fascia {

struct ShellBody {
  ShellMesh mesh;                        ///< rest nodes and triangles (body-local node numbers)
  ShellMaterial material;
  double density = 0.0;                  ///< kg/m^3
  std::vector<int> node_frame;           ///< model frame of each node (set by add_shell_body)
  std::vector<ShellElementRest> elements;
  /// Lumped node mass \f$m_a = \sum_e \rho t A_e / 3\f$ (kg) and isotropic rotational inertia
  /// \f$J_a = \sum_e \tfrac{\rho t A_e}{3} (\tfrac{A_e}{12} + \tfrac{t^2}{12})\f$ (kg m^2): the order
  /// of the inertia of the node's third of the triangle about the node, so that the rotation
  /// DOF have a mass and implicit dynamics stays regular.
  std::vector<double> node_mass;
  std::vector<double> node_inertia;
  double area = 0.0;                     ///< m^2
};

/// Prepares the elements (rest orientations of the nodes: identity). Throws
/// std::invalid_argument for a degenerate triangle, a node index out of range, a non-positive
/// thickness, modulus or density, or a Poisson ratio outside (-1, 0.5).
ShellBody make_shell_body(ShellMesh mesh, const ShellMaterial& material, double density);

}  // namespace fascia
