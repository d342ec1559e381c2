#include "fascia/shell/shell_body.hpp"

#include <stdexcept>
#include <string>

namespace fascia {

ShellBody make_shell_body(ShellMesh mesh, const ShellMaterial& material, double density) {
  if (!(material.thickness > 0.0)) throw std::invalid_argument("shell thickness must be > 0");
  if (!(material.young > 0.0)) throw std::invalid_argument("shell Young's modulus must be > 0");
  if (!(material.poisson > -1.0 && material.poisson < 0.5)) throw std::invalid_argument("shell Poisson ratio must be in (-1, 0.5)");
  if (!(density > 0.0)) throw std::invalid_argument("shell density must be > 0");
  if (mesh.triangles.empty()) throw std::invalid_argument("shell mesh has no triangle");
  ShellBody body;
  body.material = material;
  body.density = density;
  const int n = static_cast<int>(mesh.nodes.size());
  body.node_mass.assign(n, 0.0);
  body.node_inertia.assign(n, 0.0);
  const double t = material.thickness;
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    const std::array<int, 3>& tri = mesh.triangles[e];
    std::array<Vec3, 3> x;
    for (int a = 0; a < 3; ++a) {
      if (tri[a] < 0 || tri[a] >= n) throw std::invalid_argument("shell triangle " + std::to_string(e) + " has a node out of range");
      x[a] = mesh.nodes[tri[a]];
    }
    const std::array<Mat3, 3> R = {Mat3::Identity(), Mat3::Identity(), Mat3::Identity()};
    try {
      body.elements.push_back(make_shell_element(tri, x, R, material));
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument("shell triangle " + std::to_string(e) + ": " + err.what());
    }
    const double A = body.elements.back().area;
    body.area += A;
    for (int a = 0; a < 3; ++a) {
      const double m = density * t * A / 3.0;
      body.node_mass[tri[a]] += m;
      body.node_inertia[tri[a]] += m * (A + t * t) / 12.0;
    }
  }
  body.mesh = std::move(mesh);
  return body;
}

}  // namespace fascia
