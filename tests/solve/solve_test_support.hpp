#pragma once
/// @file
/// Scenes and helpers shared by the solver tests (tests/solve): small YAML scenes built in
/// memory, the dense stiffness of a model at a state, near-zero eigenvalue counts, and
/// centres of mass.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <sstream>
#include <string>
#include <vector>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/simulation.hpp"
#include "fascia/solve/mechanical_system.hpp"

namespace fascia::test {

/// Builds a model from a YAML scene held in a string.
inline Model model_from_yaml(const std::string& yaml, const std::string& name = "test.yaml") {
  return build_model(load_scene_from_string(yaml, name));
}

/// Options of the small cantilever scene used by several tests.
struct CantileverOptions {
  int nx = 9, ny = 3, nz = 3;        ///< frames per axis
  double length = 4.0;               ///< along x (m); section 1 x 1 m centred on the x axis
  double young = 1.0e5;              ///< Pa
  double poisson = 0.3;
  double mass = 100.0;               ///< kg
  std::string shape = "trilinear";
  int per_cell = 2;
  double gravity = -9.81;            ///< z component (m/s^2)
  double tip_force = 0.0;            ///< z force at the material point [length, 0, 0] (N)
  std::string solver_block;          ///< the YAML `solver:` map, e.g. "{kind: static}"
};

inline std::string cantilever_yaml(const CantileverOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << "gravity: [0, 0, " << o.gravity << "]\n"
    << "bodies:\n"
    << "  - name: beam\n"
    << "    geometry: {box: {min: [0, -0.5, -0.5], max: [" << o.length << ", 0.5, 0.5]}}\n"
    << "    frames: {grid: [" << o.nx << ", " << o.ny << ", " << o.nz << "]}\n"
    << "    integration: {per_cell: " << o.per_cell << "}\n"
    << "    shape_function: " << o.shape << "\n"
    << "    material: {law: stvk, young: " << o.young << ", poisson: " << o.poisson << "}\n"
    << "    mass: " << o.mass << "\n"
    << "constraints:\n"
    << "  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}\n";
  if (o.tip_force != 0.0)
    s << "loads:\n  - {body: beam, point: [" << o.length << ", 0, 0], force: [0, 0, " << o.tip_force << "]}\n";
  s << "solver: " << (o.solver_block.empty() ? "{kind: static}" : o.solver_block) << "\n"
    << "probes:\n"
    << "  - {name: tip, body: beam, point: [" << o.length << ", 0, 0]}\n"
    << "  - {name: mid, body: beam, point: [" << 0.5 * o.length << ", 0.25, 0.25]}\n"
    << "  - {name: end, body: beam, frame_near: [" << o.length << ", 0, 0]}\n";
  return s.str();
}

/// The dense tangent stiffness of the model at `state` (all DOF, constraints not applied).
inline MatX dense_stiffness(const Model& model, const State& state, double load_factor = 1.0,
                            GeometricStiffness mode = GeometricStiffness::Symmetric) {
  MechanicalSystem system(model);
  system.set_state(state);
  system.assemble_stiffness(load_factor, mode);
  SparseMatrix K;
  system.stiffness().to_sparse(K);
  return MatX(K);
}

/// Eigenvalues of a symmetric matrix (ascending).
inline VecX symmetric_eigenvalues(const MatX& A) {
  Eigen::SelfAdjointEigenSolver<MatX> solver(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

/// Number of eigenvalues of magnitude at most `relative` times the largest magnitude.
inline int count_near_zero(const VecX& eigenvalues, double relative) {
  const double largest = eigenvalues.cwiseAbs().maxCoeff();
  int n = 0;
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k)
    if (std::abs(eigenvalues[k]) <= relative * largest) ++n;
  return n;
}

/// The rows and columns of A whose DOF are not prescribed by the model's constraints.
inline MatX free_block(const Model& model, const MatX& A) {
  std::vector<int> free;
  std::vector<char> fixed(model.dof_count(), 0);
  for (const Constraint& c : model.constraints)
    for (int i : c.frames)
      for (int d = 0; d < 6; ++d)
        if (c.dofs[d]) fixed[6 * i + d] = 1;
  for (int k = 0; k < model.dof_count(); ++k)
    if (!fixed[k]) free.push_back(k);
  MatX out(free.size(), free.size());
  for (std::size_t a = 0; a < free.size(); ++a)
    for (std::size_t b = 0; b < free.size(); ++b) out(a, b) = A(free[a], free[b]);
  return out;
}

/// Finds a probe result by name (fails the test if absent).
inline const ProbeResult& probe(const RunResult& result, const std::string& name) {
  for (const ProbeResult& p : result.probes)
    if (p.name == name) return p;
  ADD_FAILURE() << "no probe named " << name;
  static ProbeResult none;
  return none;
}

/// Relative difference of two vectors, |a - b| / max(|a|, |b|).
inline double relative_error(const Vec3& a, const Vec3& b) {
  const double scale = std::max({a.norm(), b.norm(), 1e-300});
  return (a - b).norm() / scale;
}

/// Rotation of the polar decomposition F = Q U.
inline Mat3 polar_rotation(const Mat3& F) {
  Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 Q = svd.matrixU() * svd.matrixV().transpose();
  if (Q.determinant() < 0.0) {  // inverted material: keep a proper rotation
    Mat3 U = svd.matrixU();
    U.col(2) *= -1.0;
    Q = U * svd.matrixV().transpose();
  }
  return Q;
}

/// Rotation vector of the material (polar rotation of F) at the integration point of body 0
/// nearest the rest position `where`.
inline Vec3 material_rotation_near(const Model& model, const State& state, const Vec3& where) {
  const IntegrationTable& t = model.bodies[0].points;
  int best = 0;
  for (int s = 1; s < t.size(); ++s)
    if ((t.rest_position[s] - where).norm() < (t.rest_position[best] - where).norm()) best = s;
  FrameRotations r;
  r.update(model, state);
  return rotation_vector_from_quat(Quat(polar_rotation(deformation_gradient(t, best, state, r))));
}

/// Total mass of the frames (lumped translational masses).
inline double lumped_total_mass(const Model& model) {
  double m = 0.0;
  for (const FrameInertia& fi : model.frame_inertia) m += fi.mass;
  return m;
}

/// Total mass of the integration points, rho * sum v_s.
inline double point_total_mass(const Model& model) {
  double m = 0.0;
  for (const Body& b : model.bodies)
    for (double v : b.points.volume) m += b.density * v;
  return m;
}

}  // namespace fascia::test
