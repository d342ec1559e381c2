#include "fascia/forces/cell_elasticity.hpp"

#include "fascia/forces/elastic_entry.hpp"
#include "fascia/forces/ordered_parallel.hpp"

namespace fascia {

namespace {

/// Per-cell results of one chunk, reused from call to call.
struct CellResult {
  double energy = 0.0;
  VecX gradient, magnitude;  ///< 6 per frame of the cell, in the cell's frame order
  MatX hessian;              ///< 6nf x 6nf
};

/// A point's vec(dF) Jacobian on its own n frames (9 x 6n, in its entry order), v B^T A,
/// v B^T A B and v A_q_alpha^T B: a point couples only its own frames, not all the cell's.
struct PointMatrices {
  Eigen::Matrix<double, 9, Eigen::Dynamic> B;
  Eigen::Matrix<double, Eigen::Dynamic, 9> Y;
  Eigen::Matrix<double, 3, Eigen::Dynamic> coupling;
};

/// A thread's work arrays.
struct CellScratch {
  std::vector<CellPointInput> input;
  CellModes modes;
  /// A point's matrices, one set per neighbour count (a resize to another size reallocates).
  std::vector<PointMatrices> by_count;
  Eigen::Matrix<double, 3, Eigen::Dynamic> coupling;  ///< K_alpha_q of the cell

  PointMatrices& point(int n) {
    if (static_cast<int>(by_count.size()) <= n) by_count.resize(n + 1);
    PointMatrices& m = by_count[n];
    if (m.B.cols() != 6 * n) {
      m.B.resize(9, 6 * n);
      m.Y.resize(6 * n, 9);
      m.coupling.resize(3, 6 * n);
    }
    return m;
  }
};

/// Adds a point's stiffness K = Y B (Y = v B^T A, 6n x 9; B 9 x 6n) and mode coupling X (3 x 6n)
/// to the cell's, by the entries' slots in the cell. A is symmetric, so only the blocks
/// (k, l >= k) of K are formed and the others added as their transposes (10 of 16 products for
/// linear weights).
template <class YMat, class BMat, class XMat>
void add_symmetric_point_tangents(const IntegrationTable& t, const StrainCells& cells, int s, const YMat& Y,
                                  const BMat& B, const XMat& X, CellScratch& w, CellResult& out) {
  const int first = t.begin(s), n = t.end(s) - first;
  for (int k = 0; k < n; ++k) {
    const int slot_k = cells.slot[first + k];
    for (int l = k; l < n; ++l) {
      const int slot_l = cells.slot[first + l];
      const Mat6 block = Y.template middleRows<6>(6 * k).lazyProduct(B.template middleCols<6>(6 * l));
      out.hessian.template block<6, 6>(6 * slot_k, 6 * slot_l) += block;
      if (l != k) out.hessian.template block<6, 6>(6 * slot_l, 6 * slot_k) += block.transpose();
    }
    w.coupling.template middleCols<6>(6 * slot_k) += X.template middleCols<6>(6 * k);
  }
}

/// v B^T A B and v A_q_alpha^T B of a point with N frames, in fixed-size matrices (vectorised).
template <int N>
void add_fixed_point_tangents(const IntegrationTable& t, const StrainCells& cells, int s, const PointTerms& terms,
                              double v, const PointMatrices& m, CellScratch& w, CellResult& out) {
  const Eigen::Matrix<double, 9, 6 * N> B = m.B;
  const Eigen::Matrix<double, 6 * N, 9> Y = v * B.transpose().lazyProduct(terms.A);
  const Eigen::Matrix<double, 3, 6 * N> X = (v * terms.A_q_alpha.transpose()).lazyProduct(B);
  add_symmetric_point_tangents(t, cells, s, Y, B, X, w, out);
}

/// Adds a point's stiffness v B^T A B (on its n entries) and its mode coupling v A_qa^T B to the
/// cell's. Coefficient-based products (lazyProduct): at these sizes Eigen's GEMM spends more on
/// packing its operands than on the product; fixed sizes for the linear (4) and trilinear (8)
/// weights.
void add_point_tangents(const IntegrationTable& t, const StrainCells& cells, int s, const PointTerms& terms, double v,
                        PointMatrices& m, CellScratch& w, CellResult& out) {
  switch (t.end(s) - t.begin(s)) {
    case 4: return add_fixed_point_tangents<4>(t, cells, s, terms, v, m, w, out);
    case 8: return add_fixed_point_tangents<8>(t, cells, s, terms, v, m, w, out);
    default: break;
  }
  m.Y.noalias() = v * m.B.transpose().lazyProduct(terms.A);
  m.coupling.noalias() = (v * terms.A_q_alpha.transpose()).lazyProduct(m.B);
  add_symmetric_point_tangents(t, cells, s, m.Y, m.B, m.coupling, w, out);
}

void evaluate_cell(const Body& body, int c, const FrameRotations& r, GeometricStiffness mode, bool gradient,
                   bool magnitude, bool tangents, CellScratch& w, CellResult& out) {
  const IntegrationTable& t = body.points;
  const StrainCells& cells = body.strain_cells;
  const int nf = cells.frames_of(c);
  gather_cell_inputs(body, c, r, w.input);
  solve_cell_modes(*body.law, w.input, mode, tangents, w.modes);
  const CellModes& modes = w.modes;
  out.energy = 0.0;
  if (gradient) out.gradient.setZero(6 * nf);
  if (magnitude) out.magnitude.setZero(6 * nf);
  if (tangents) {
    out.hessian.setZero(6 * nf, 6 * nf);
    w.coupling.setZero(3, 6 * nf);
  }
  for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
    const int s = cells.point[k];
    const PointTerms& terms = modes.points[k - cells.offset[c]];
    const double v = t.volume[s];
    out.energy += v * terms.stress.energy_density;
    PointMatrices* m = tangents ? &w.point(t.end(s) - t.begin(s)) : nullptr;
    for (int e = t.begin(s); e < t.end(s); ++e) {
      const int slot = cells.slot[e];
      const Vec3 a = lever_arm(t, e, r);
      const Mat3& C = r.relative[t.frame[e]];
      if (gradient) {
        const Vec6 g = v * deformation_gradient_jacobian_transpose(a, t.gradient[e], t.weight[e], C, terms.P);
        out.gradient.segment<6>(6 * slot) += g;
        if (magnitude) out.magnitude.segment<6>(6 * slot) += g.cwiseAbs();
      }
      if (!tangents) continue;
      m->B.middleCols<6>(6 * (e - t.begin(s))) = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], C);
      if (mode != GeometricStiffness::Off)
        out.hessian.block<3, 3>(6 * slot + 3, 6 * slot + 3) +=
            entry_geometric_block(a, t.gradient[e], t.weight[e], C, terms.P, v, mode);
    }
    if (tangents) add_point_tangents(t, cells, s, terms, v, *m, w, out);
  }
  if (tangents) {
    // The static condensation of the cell's modes: - K_q_alpha K_alpha_alpha^-1 K_alpha_q.
    const Eigen::LDLT<Mat3> factor(modes.K_alpha_alpha);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> solved = factor.solve(w.coupling);
    out.hessian.noalias() -= w.coupling.transpose() * solved;
  }
}

/// Adds one cell's result to the request's outputs.
void add_cell(const StrainCells& cells, int c, const CellResult& cell, const StencilBlocks* blocks,
              const PotentialRequest& request) {
  const int nf = cells.frames_of(c);
  const int* frames = &cells.frame[cells.frame_offset[c]];
  if (request.energy) *request.energy += cell.energy;
  for (int k = 0; k < nf; ++k) {
    if (request.gradient) request.gradient->segment<6>(6 * frames[k]) += cell.gradient.segment<6>(6 * k);
    if (request.gradient_magnitude)
      request.gradient_magnitude->segment<6>(6 * frames[k]) += cell.magnitude.segment<6>(6 * k);
  }
  if (!request.hessian) return;
  const int* pairs = blocks->of(c);
  for (int k = 0; k < nf; ++k)
    for (int l = 0; l < nf; ++l) request.hessian->block(pairs[k * nf + l]) += cell.hessian.block<6, 6>(6 * k, 6 * l);
}

}  // namespace

void evaluate_cell_elasticity(const Model& model, int b, const FrameRotations& r, const PotentialRequest& request,
                              ForceScratch& scratch) {
  const Body& body = model.bodies[static_cast<std::size_t>(b)];
  const StrainCells& cells = body.strain_cells;
  if (cells.empty()) return;
  const bool tangents = request.hessian != nullptr;
  const bool gradient = request.gradient != nullptr || request.gradient_magnitude != nullptr;
  const bool magnitude = request.gradient_magnitude != nullptr;
  const StencilBlocks* blocks = tangents ? &request.pattern->blocks({StencilKind::StrainCells, b}) : nullptr;
  // The results and the threads' work arrays, reused from call to call (no allocation once grown).
  std::vector<CellResult>& results = scratch.get<std::vector<CellResult>>();
  PerThread<CellScratch>& work = scratch.get<PerThread<CellScratch>>().for_team();
  evaluate_in_order(
      cells.size(), body.points.size() >= kParallelWork, results,
      [&](int c) {
        const long n = 6L * cells.frames_of(c);
        return tangents ? n * n : n;
      },
      [&](int c, CellResult& out) {
        evaluate_cell(body, c, r, request.geometric, gradient, magnitude, tangents, work.mine(), out);
      },
      [&](int c, const CellResult& cell) { add_cell(cells, c, cell, blocks, request); });
}

}  // namespace fascia
