#include "fascia/forces/fem_forces.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "fascia/fem/corotational_element.hpp"
#include "fascia/fem/stvk_element.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/forces/element_colouring.hpp"
#include "fascia/forces/ordered_parallel.hpp"
#include "fascia/math/polar_decomposition.hpp"

namespace fascia {

namespace {

/// Consecutive elements that a thread evaluates and adds together (element_colouring.hpp): long
/// enough to keep the mesh's locality (128 elements), short enough that a colour holds several
/// runs (a body has at least 32 runs, of 8 elements at least). From the mesh alone, so that the
/// sums do not depend on the number of threads. Measured: runs of 128 on the 384 hexahedra of
/// examples/fem_cantilever_hex.yaml left 3 runs in 2 colours, and its static step took 159
/// against 150 ms for the ordered evaluation before.
int element_run_length(int elements) { return std::clamp(elements / 32, 8, 128); }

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

/// Adds one element's gradient and Hessian blocks (`pairs`: its stencil's blocks, null without a
/// Hessian) to the request.
void add_element_derivatives(const PotentialRequest& request, const int* pairs, int n, const ElementNodes& g,
                             const ElementEvaluation& ev) {
  if (request.gradient)
    for (int a = 0; a < n; ++a) {
      request.gradient->segment<3>(6 * g.frame[a]) += ev.gradient.segment<3>(3 * a);
      if (request.gradient_magnitude)
        request.gradient_magnitude->segment<3>(6 * g.frame[a]) += ev.gradient.segment<3>(3 * a).cwiseAbs();
    }
  if (request.hessian)
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < n; ++c)
        request.hessian->block(pairs[a * n + c]).topLeftCorner<3, 3>() += ev.hessian.block<3, 3>(3 * a, 3 * c);
}

/// The elements sorted by their centroid's coordinate along the longest side of the body's
/// bounding box (ties in element order). Runs of this order are slices across the body, each
/// meeting the slices beside it only, so that a few colours hold many runs whatever the mesh's
/// numbering (in gmsh's liver every run of 128 elements meets every other: 7 colours of one run).
std::vector<int> order_along_longest_axis(const FemBody& fem) {
  const int count = fem.mesh.element_count();
  const int n = fem.nodes_per_element();
  std::vector<Vec3> centroid(static_cast<std::size_t>(count), Vec3::Zero());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int e = 0; e < count; ++e) {
    for (int a = 0; a < n; ++a) centroid[static_cast<std::size_t>(e)] += fem.mesh.nodes[fem.mesh.element(e)[a]];
    centroid[static_cast<std::size_t>(e)] /= n;
    lo = lo.cwiseMin(centroid[static_cast<std::size_t>(e)]);
    hi = hi.cwiseMax(centroid[static_cast<std::size_t>(e)]);
  }
  int axis = 0;
  if (count > 0) (hi - lo).maxCoeff(&axis);
  std::vector<int> order(static_cast<std::size_t>(count));
  for (int e = 0; e < count; ++e) order[static_cast<std::size_t>(e)] = e;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return centroid[static_cast<std::size_t>(a)][axis] < centroid[static_cast<std::size_t>(b)][axis];
  });
  return order;
}

/// What the FEM terms keep from call to call: each body's element colouring (made on first use,
/// remade if the body's elements or node frames differ), and the elements' energies.
struct FemScratch {
  struct Coloured {
    std::vector<int> frames;  ///< the element frames it was made for
    ElementColouring colouring;
  };
  std::vector<Coloured> bodies;
  std::vector<double> energies;

  const ElementColouring& colouring_of(const FemBody& fem) {
    for (const Coloured& c : bodies)
      if (has_frames(fem, c.frames)) return c.colouring;
    std::vector<int> frames = fem_element_stencils(fem).frame;  // every element's node frames, in order
    const int frame_count = frames.empty() ? 0 : *std::max_element(frames.begin(), frames.end()) + 1;
    const int run = element_run_length(fem.mesh.element_count());
    ElementColouring colouring = colour_element_runs(frames, fem.nodes_per_element(), frame_count, run);
    ElementColouring sliced =
        colour_element_runs(frames, fem.nodes_per_element(), frame_count, run, order_along_longest_axis(fem));
    // The mesh's own order keeps its locality (a run's elements share nodes); slices where they
    // need fewer colours (both have the same runs, so more runs a colour).
    if (sliced.colours() < colouring.colours()) colouring = std::move(sliced);
    bodies.push_back({std::move(frames), std::move(colouring)});
    return bodies.back().colouring;
  }

 private:
  /// Whether `frames` are fem's element stencils' frames, compared in place (no allocation in a
  /// time step).
  static bool has_frames(const FemBody& fem, const std::vector<int>& frames) {
    const int n = fem.nodes_per_element();
    if (frames.size() != static_cast<std::size_t>(fem.mesh.element_count() * n)) return false;
    std::size_t k = 0;
    for (int e = 0; e < fem.mesh.element_count(); ++e)
      for (int a = 0; a < n; ++a)
        if (frames[k++] != fem.node_frame[fem.mesh.element(e)[a]]) return false;
    return true;
  }
};

/// Element e evaluated: energies[e] its energy, add(e, nodes, evaluation) its derivatives.
template <class Add>
void evaluate_and_add(const FemBody& fem, int e, const State& state, const ElementRequest& rq,
                      std::vector<double>& energies, Add&& add) {
  const ElementNodes g = gather(fem, e, state);
  const ElementEvaluation ev = evaluate_element_or_nan(fem, e, g, rq);
  energies[static_cast<std::size_t>(e)] = ev.energy;
  add(e, g, ev);
}

/// Every element of `fem` on the calling thread, in element order (evaluate_and_add).
template <class Add>
void evaluate_in_element_order(const FemBody& fem, const State& state, const ElementRequest& rq,
                               std::vector<double>& energies, Add&& add) {
  energies.resize(static_cast<std::size_t>(fem.mesh.element_count()));
  for (int e = 0; e < fem.mesh.element_count(); ++e) evaluate_and_add(fem, e, state, rq, energies, add);
}

/// The same on threads, a colour of runs at a time: the runs of a colour share no frame, so
/// each adds its own elements' derivatives, in the colouring's order; every sum is formed in the same
/// order whatever the number of threads. An exception thrown by an evaluation is rethrown here.
template <class Add>
void evaluate_by_colour(const FemBody& fem, const State& state, const ElementRequest& rq,
                        const ElementColouring& colouring, std::vector<double>& energies, Add&& add) {
  energies.resize(static_cast<std::size_t>(fem.mesh.element_count()));
  std::exception_ptr failure;
  for (int c = 0; c < colouring.colours() && !failure; ++c) {
    const int begin = colouring.offset[static_cast<std::size_t>(c)];
    const int end = colouring.offset[static_cast<std::size_t>(c) + 1];
#pragma omp parallel for schedule(dynamic, 1) if (end - begin > 1)
    for (int i = begin; i < end; ++i) {
      try {
        const int run = colouring.runs[static_cast<std::size_t>(i)];
        for (int k = colouring.run_begin(run); k < colouring.run_end(run); ++k)
          evaluate_and_add(fem, colouring.element(k), state, rq, energies, add);
      } catch (...) {
#pragma omp critical(fascia_fem_colour_failure)
        if (!failure) failure = std::current_exception();
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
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
  FemScratch& work = scratch.get<FemScratch>();
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (!body.fem || !selects(only_body, b)) continue;
    const FemBody& fem = *body.fem;
    // Looked up here, before the threads: they only read it (BodyStencilBlocks, which sets its
    // lookup on first use, once raced here: a crash on a loaded machine).
    const StencilBlocks* blocks =
        rq.hessian ? &request.pattern->blocks({StencilKind::Elements, static_cast<int>(b)}) : nullptr;
    const auto add = [&](int e, const ElementNodes& g, const ElementEvaluation& ev) {
      add_element_derivatives(request, blocks ? blocks->of(e) : nullptr, fem.nodes_per_element(), g, ev);
    };
    if (fem.mesh.element_count() * fem.nodes_per_element() >= kParallelWork)
      evaluate_by_colour(fem, state, rq, work.colouring_of(fem), work.energies, add);
    else
      evaluate_in_element_order(fem, state, rq, work.energies, add);
    if (request.energy)
      for (double energy : work.energies) *request.energy += energy;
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
