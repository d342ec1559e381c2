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

/// A thread's work arrays.
struct CellScratch {
  std::vector<CellPointInput> input;
  CellModes modes;
  Eigen::Matrix<double, 9, Eigen::Dynamic> B;  ///< a point's vec(dF) Jacobian on the cell's frames
  Eigen::Matrix<double, Eigen::Dynamic, 9> Y;  ///< v B^T A
  Eigen::Matrix<double, 3, Eigen::Dynamic> coupling;  ///< K_alpha_q of the cell
};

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
    w.B.resize(9, 6 * nf);
    w.coupling.setZero(3, 6 * nf);
  }
  for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
    const int s = cells.point[k];
    const PointTerms& terms = modes.points[k - cells.offset[c]];
    const double v = t.volume[s];
    out.energy += v * terms.stress.energy_density;
    if (tangents) w.B.setZero();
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
      w.B.middleCols<6>(6 * slot) = deformation_gradient_jacobian(a, t.gradient[e], t.weight[e], C);
      if (mode != GeometricStiffness::Off)
        out.hessian.block<3, 3>(6 * slot + 3, 6 * slot + 3) +=
            entry_geometric_block(a, t.gradient[e], t.weight[e], C, terms.P, v, mode);
    }
    if (!tangents) continue;
    w.Y.noalias() = v * w.B.transpose() * terms.A;
    out.hessian.noalias() += w.Y * w.B;
    w.coupling.noalias() += (v * terms.A_q_alpha.transpose()) * w.B;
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
