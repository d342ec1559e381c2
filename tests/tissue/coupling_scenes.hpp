#pragma once
/// @file
/// Scenes of FEM blocks bound by connective tissue (SPEC section 7, figure 10), for the coupling
/// tests: an upper hex block on z in [1, 1.5], a tissue layer on [0.5, 1] and a lower hex block on
/// [0, 0.5], all 1 x 1 m across. The tissue shares the blocks' face nodes at z = 1 and z = 0.5
/// (coupling: shared_frames), or is tied to the faces by a penalty (coupling: penalty).

#include <sstream>
#include <string>

namespace fascia::test {

struct CouplingOptions {
  bool tissue = true;           ///< the tissue layer between the blocks
  bool fix_upper = true;        ///< fix the upper block (all DOF)
  double gravity = -9.81;       ///< z (m/s^2)
  double tissue_young = 1.0e6;  ///< Pa
  std::string solver = "{kind: static}";
  std::string coupling = "shared_frames";  ///< the tissue's coupling (shared_frames: the paper's)
};

inline std::string coupling_yaml(const CouplingOptions& o) {
  std::ostringstream s;
  s << "gravity: [0, 0, " << o.gravity << "]\n"
    << "bodies:\n"
    << "  - {name: upper, model: fem_hex, geometry: {box: {min: [0, 0, 1.0], max: [1, 1, 1.5]}}, mesh: {grid: [4, 4, 2]},\n"
    << "     material: {young: 1.0e7, poisson: 0.3}, density: 1000}\n"
    << "  - {name: lower, model: fem_hex, geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}}, mesh: {grid: [4, 4, 2]},\n"
    << "     material: {young: 1.0e7, poisson: 0.3}, density: 1000}\n";
  if (o.tissue)
    s << "  - name: tissue\n"
      << "    model: tissue\n"
      << "    region: {box: {min: [0, 0, 0.5], max: [1, 1, 1.0]}}\n"
      << "    frames: {poisson_radius: 0.2, seed: 7}\n"
      << "    integration: {poisson_radius: 0.08, seed: 8}\n"
      << "    material: {young: " << o.tissue_young << ", poisson: 0.3}\n"
      << "    density: 100\n"
      << "    coupling: " << o.coupling << "\n";
  if (o.fix_upper) s << "constraints:\n  - {body: upper, region: all, fix: all}\n";
  s << "probes:\n  - {name: bottom, body: lower, point: [0.5, 0.5, 0.0]}\n"
    << "solver: " << o.solver << "\n";
  return s.str();
}

}  // namespace fascia::test
