#include "fascia/forces/fem_forces.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fascia/fem/corotational_element.hpp"
#include "fascia/fem/stvk_element.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/math/polar_decomposition.hpp"

namespace fascia {

namespace {

struct ElementNodes {
  std::array<Vec3, kMaxElementNodes> rest{};
  std::array<Vec3, kMaxElementNodes> u{};
  std::array<int, kMaxElementNodes> frame{};
};

ElementNodes gather(const FemBody& fem, int e, const State& state) {
  ElementNodes g;
  for (int a = 0; a < fem.nodes_per_element(); ++a) {
    const int node = fem.mesh.element(e)[a];
    g.rest[a] = fem.mesh.nodes[node];
    g.frame[a] = fem.node_frame[node];
    g.u[a] = state.displacement[g.frame[a]];
  }
  return g;
}

ElementEvaluation evaluate_element(const FemBody& fem, int e, const ElementNodes& g, const ElementRequest& rq) {
  const FemElementData& d = fem.elements[e];
  if (fem.formulation == FemFormulation::Corotational) return corotational_element(d, g.rest.data(), g.u.data(), rq);
  return stvk_element(d, *fem.law, g.u.data(), rq);
}

/// Calls fn(body index, fem body, element, nodes) for every element of every FEM body.
template <class Fn>
void for_each_element(const Model& model, int only_body, const State& state, Fn&& fn) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (!body.fem || !selects(only_body, b)) continue;
    const FemBody& fem = *body.fem;
    for (int e = 0; e < fem.mesh.element_count(); ++e) fn(static_cast<int>(b), fem, e, gather(fem, e, state));
  }
}

}  // namespace

StencilTable fem_element_stencils(const FemBody& fem) {
  StencilTable t;
  std::vector<int> frames(static_cast<std::size_t>(fem.nodes_per_element()));
  for (int e = 0; e < fem.mesh.element_count(); ++e) {
    for (int a = 0; a < fem.nodes_per_element(); ++a) frames[a] = fem.node_frame[fem.mesh.element(e)[a]];
    t.add(frames.begin(), frames.end());
  }
  return t;
}

namespace {

/// One element's evaluation and where it goes.
struct ElementResult {
  ElementNodes nodes;
  ElementEvaluation evaluation;
};

/// evaluate_element, with an element turned inside out so far that its rotation is undefined
/// given infinite energy (a line search backs off) and NaN derivatives (the solvers report a
/// divergence or cut the step) rather than an exception through the solver.
ElementEvaluation evaluate_element_or_nan(const FemBody& fem, int e, const ElementNodes& g, const ElementRequest& rq) {
  try {
    return evaluate_element(fem, e, g, rq);
  } catch (const std::domain_error&) {
    const int n = fem.nodes_per_element();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ElementEvaluation ev;
    ev.energy = std::numeric_limits<double>::infinity();
    ev.gradient = ElementVector::Constant(3 * n, nan);
    ev.hessian = ElementMatrix::Constant(3 * n, 3 * n, nan);
    return ev;
  }
}

}  // namespace

void evaluate_fem_elasticity(const Model& model, const State& state, const PotentialRequest& request, int only_body) {
  ForceScratch scratch;
  evaluate_fem_elasticity(model, state, request, only_body, scratch);
}

void evaluate_fem_elasticity(const Model& model, const State& state, const PotentialRequest& request, int only_body,
                             ForceScratch& scratch) {
  ElementRequest rq;
  rq.gradient = request.gradient != nullptr;
  rq.hessian = request.hessian != nullptr;
  rq.geometric = request.geometric != GeometricStiffness::Off;
  if (rq.hessian && !request.pattern) throw std::invalid_argument("evaluate_fem_elasticity: a Hessian needs the assembly pattern");
  BodyStencilBlocks blocks(request.pattern, StencilKind::Elements);
  // Elements on threads, added in element order (forces/ordered_parallel.hpp); the results are
  // reused from call to call.
  std::vector<ElementResult>& results = scratch.get<std::vector<ElementResult>>();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (!body.fem || !selects(only_body, b)) continue;
    const FemBody& fem = *body.fem;
    const int n = fem.nodes_per_element();
    evaluate_in_order(
        fem.mesh.element_count(), fem.mesh.element_count() * n >= kParallelWork, results,
        [&](int) { return static_cast<long>(9 * n * n); },
        [&](int e, ElementResult& out) {
          out.nodes = gather(fem, e, state);
          out.evaluation = evaluate_element_or_nan(fem, e, out.nodes, rq);
        },
        [&](int e, const ElementResult& r) {
          const ElementEvaluation& ev = r.evaluation;
          const ElementNodes& g = r.nodes;
          if (request.energy) *request.energy += ev.energy;
          if (request.gradient)
            for (int a = 0; a < n; ++a) {
              request.gradient->segment<3>(6 * g.frame[a]) += ev.gradient.segment<3>(3 * a);
              if (request.gradient_magnitude)
                request.gradient_magnitude->segment<3>(6 * g.frame[a]) += ev.gradient.segment<3>(3 * a).cwiseAbs();
            }
          if (request.hessian) {
            const int* pairs = blocks.of(static_cast<int>(b), e);
            for (int a = 0; a < n; ++a)
              for (int c = 0; c < n; ++c)
                request.hessian->block(pairs[a * n + c]).topLeftCorner<3, 3>() += ev.hessian.block<3, 3>(3 * a, 3 * c);
          }
        });
  }
}

void apply_fem_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                       int only_body) {
  ElementRequest rq;
  rq.hessian = true;
  rq.geometric = mode != GeometricStiffness::Off;
  for_each_element(model, only_body, state, [&](int, const FemBody& fem, int e, const ElementNodes& g) {
    const int n = fem.nodes_per_element();
    const ElementEvaluation ev = evaluate_element(fem, e, g, rq);
    ElementVector xe(3 * n);
    for (int a = 0; a < n; ++a) xe.segment<3>(3 * a) = x.segment<3>(6 * g.frame[a]);
    const ElementVector ye = ev.hessian * xe;
    for (int a = 0; a < n; ++a) y.segment<3>(6 * g.frame[a]) += ye.segment<3>(3 * a);
  });
}

void add_fem_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                              std::vector<Mat6>& blocks, int only_body) {
  ElementRequest rq;
  rq.hessian = true;
  rq.geometric = mode != GeometricStiffness::Off;
  for_each_element(model, only_body, state, [&](int, const FemBody& fem, int e, const ElementNodes& g) {
    const ElementEvaluation ev = evaluate_element(fem, e, g, rq);
    for (int a = 0; a < fem.nodes_per_element(); ++a)
      blocks[g.frame[a]].topLeftCorner<3, 3>() += ev.hessian.block<3, 3>(3 * a, 3 * a);
  });
}

void lock_fem_rotations(const Model& model, std::vector<char>& prescribed) {
  std::vector<char> used_by_frames(model.frame_count(), 0);
  for (const Body& b : model.bodies)
    if (!b.fem)
      for (int f : b.points.frame) used_by_frames[f] = 1;
  for (const Body& b : model.bodies) {
    if (!b.fem) continue;
    for (int f : b.fem->node_frame)
      if (!used_by_frames[f])
        for (int d = 3; d < 6; ++d) prescribed[6 * f + d] = 1;
  }
}

std::vector<FemElementStress> fem_element_stresses(const Model& model, int body, const State& state) {
  const Body& b = model.bodies.at(body);
  std::vector<FemElementStress> out;
  if (!b.fem) return out;
  const FemBody& fem = *b.fem;
  const Mat6 C0 = fem.law->tangent(Mat3::Zero());
  for (int e = 0; e < fem.mesh.element_count(); ++e) {
    const ElementNodes g = gather(fem, e, state);
    const FemElementData& d = fem.elements[e];
    const std::array<double, kMaxElementNodes> N = shape_values(fem.kind(), element_centre(fem.kind()));
    FemElementStress s;
    Mat3 H = Mat3::Zero();
    for (int a = 0; a < d.nodes; ++a) {
      s.centre += N[a] * (g.rest[a] + g.u[a]);
      H.noalias() += g.u[a] * d.centre_gradient[a].transpose();
    }
    s.F = Mat3::Identity() + H;
    if (fem.formulation == FemFormulation::StVK) {
      s.strain = green_strain(H);
      s.stress = fem.law->stress(s.strain);
    } else {
      const PolarDecomposition p = polar_decomposition(s.F);
      s.strain = p.S - Mat3::Identity();
      s.stress = stress_from_voigt(C0 * strain_to_voigt(s.strain));
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace fascia
