#include "fascia/forces/shell_forces.hpp"

#include <limits>
#include <vector>
#include <stdexcept>

#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

namespace {

struct TriangleNodes {
  std::array<Vec3, 3> x{};
  std::array<Mat3, 3> R{};
  std::array<int, 3> frame{};
};

TriangleNodes gather(const Model& model, const ShellBody& shell, const ShellElementRest& e, const State& state) {
  TriangleNodes g;
  for (int a = 0; a < 3; ++a) {
    const int f = shell.node_frame[e.node[a]];
    g.frame[a] = f;
    g.x[a] = (model.rest_position[f] - e.centroid) + state.displacement[f];  // see ShellElementRest::centroid
    g.R[a] = state.orientation[f].toRotationMatrix();
  }
  return g;
}

/// The element's Hessian in the requested mode (see the header).
ShellElementEvaluation evaluate(const ShellElementRest& e, const TriangleNodes& g, bool gradient, bool hessian,
                                GeometricStiffness mode) {
  ShellElementRequest rq;
  rq.gradient = gradient || (hessian && mode == GeometricStiffness::Full);
  rq.hessian = hessian;
  rq.material_only = mode == GeometricStiffness::Off;
  ShellElementEvaluation ev;
  try {
    ev = shell_element(e, g.x, g.R, rq);
  } catch (const std::domain_error&) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ev.energy = std::numeric_limits<double>::infinity();
    ev.gradient.setConstant(nan);
    ev.hessian.setConstant(nan);
    return ev;
  }
  if (hessian && mode == GeometricStiffness::Full)
    for (int a = 0; a < 3; ++a) ev.hessian.block<3, 3>(6 * a + 3, 6 * a + 3) -= 0.5 * skew(ev.gradient.segment<3>(6 * a + 3));
  return ev;
}

/// One triangle's nodes and evaluation.
struct TriangleResult {
  TriangleNodes nodes;
  ShellElementEvaluation evaluation;
};

/// Evaluates the triangles of every shell body on OpenMP threads, then calls
/// consume(body, element, nodes, evaluation) for each one in element order on the calling thread
/// (forces/ordered_parallel.hpp): the sums the caller forms do not depend on the number of
/// threads.
template <class Consume>
void for_each_triangle_evaluated(const Model& model, int only_body, const State& state, bool gradient, bool hessian,
                                 GeometricStiffness mode, ForceScratch& scratch, Consume&& consume) {
  // The results, reused from call to call (no allocation once grown).
  std::vector<TriangleResult>& results = scratch.get<std::vector<TriangleResult>>();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (!body.shell || !selects(only_body, b)) continue;
    const ShellBody& shell = *body.shell;
    evaluate_in_order(
        static_cast<int>(shell.elements.size()), /*parallel=*/true, results,
        [](int) { return static_cast<long>(sizeof(TriangleResult) / sizeof(double)); },
        [&](int e, TriangleResult& out) {
          out.nodes = gather(model, shell, shell.elements[e], state);
          out.evaluation = evaluate(shell.elements[e], out.nodes, gradient, hessian, mode);
        },
        [&](int e, const TriangleResult& r) { consume(static_cast<int>(b), e, r.nodes, r.evaluation); });
  }
}

}  // namespace

StencilTable shell_element_stencils(const ShellBody& shell) {
  StencilTable t;
  for (const ShellElementRest& e : shell.elements) {
    const std::array<int, 3> frames = {shell.node_frame[e.node[0]], shell.node_frame[e.node[1]], shell.node_frame[e.node[2]]};
    t.add(frames.begin(), frames.end());
  }
  return t;
}

void evaluate_shell_elasticity(const Model& model, const State& state, const PotentialRequest& request, int only_body) {
  ForceScratch scratch;
  evaluate_shell_elasticity(model, state, request, only_body, scratch);
}

void evaluate_shell_elasticity(const Model& model, const State& state, const PotentialRequest& request, int only_body,
                               ForceScratch& scratch) {
  if (request.hessian && !request.pattern) throw std::invalid_argument("evaluate_shell_elasticity: a Hessian needs the assembly pattern");
  BodyStencilBlocks blocks(request.pattern, StencilKind::Elements);
  for_each_triangle_evaluated(model, only_body, state, request.gradient != nullptr, request.hessian != nullptr, request.geometric,
                              scratch, [&](int b, int e, const TriangleNodes& g, const ShellElementEvaluation& ev) {
    if (request.energy) *request.energy += ev.energy;
    if (request.gradient)
      for (int a = 0; a < 3; ++a) {
        request.gradient->segment<6>(6 * g.frame[a]) += ev.gradient.segment<6>(6 * a);
        if (request.gradient_magnitude)
          request.gradient_magnitude->segment<6>(6 * g.frame[a]) += ev.gradient.segment<6>(6 * a).cwiseAbs();
      }
    if (request.hessian) {
      const int* pairs = blocks.of(b, e);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) request.hessian->block(pairs[a * 3 + c]) += ev.hessian.block<6, 6>(6 * a, 6 * c);
    }
  });
}

void apply_shell_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                         int only_body) {
  ForceScratch scratch;
  apply_shell_hessian(model, state, mode, x, y, only_body, scratch);
}

void apply_shell_hessian(const Model& model, const State& state, GeometricStiffness mode, const VecX& x, VecX& y,
                         int only_body, ForceScratch& scratch) {
  for_each_triangle_evaluated(model, only_body, state, false, true, mode, scratch,
                              [&](int, int, const TriangleNodes& g, const ShellElementEvaluation& ev) {
    ShellVector18 xe;
    for (int a = 0; a < 3; ++a) xe.segment<6>(6 * a) = x.segment<6>(6 * g.frame[a]);
    const ShellVector18 ye = ev.hessian * xe;
    for (int a = 0; a < 3; ++a) y.segment<6>(6 * g.frame[a]) += ye.segment<6>(6 * a);
  });
}

void add_shell_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                                std::vector<Mat6>& blocks, int only_body) {
  ForceScratch scratch;
  add_shell_hessian_diagonal(model, state, mode, blocks, only_body, scratch);
}

void add_shell_hessian_diagonal(const Model& model, const State& state, GeometricStiffness mode,
                                std::vector<Mat6>& blocks, int only_body, ForceScratch& scratch) {
  for_each_triangle_evaluated(model, only_body, state, false, true, mode, scratch,
                              [&](int, int, const TriangleNodes& g, const ShellElementEvaluation& ev) {
    for (int a = 0; a < 3; ++a) blocks[g.frame[a]] += ev.hessian.block<6, 6>(6 * a, 6 * a);
  });
}

double shell_body_energy(const Model& model, int body, const State& state) {
  double u = 0.0;
  const Body& b = model.bodies.at(body);
  if (!b.shell) return u;
  for (const ShellElementRest& el : b.shell->elements) u += evaluate(el, gather(model, *b.shell, el, state), false, false, GeometricStiffness::Symmetric).energy;
  return u;
}

}  // namespace fascia
