#include "fascia/forces/frame_elasticity.hpp"

#include <stdexcept>

#include "fascia/forces/cell_elasticity.hpp"
#include "fascia/forces/elastic_entry.hpp"
#include "fascia/forces/enhanced_strain.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

namespace {

/// A point's B matrices and A B, one per neighbour (work storage of evaluate_elasticity).
struct PointJacobians {
  std::vector<Mat96> B, AB;
};

using Mat36 = Eigen::Matrix<double, 3, 6>;

Mat96 entry_jacobian(const IntegrationTable& t, int e, const FrameRotations& r) {
  return deformation_gradient_jacobian(lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[t.frame[e]]);
}

/// Calls `point(s, terms)` for every integration point of the body in no strain cell.
template <class PointFn>
void visit_plain_points(const Body& body, const FrameRotations& r, GeometricStiffness mode, bool tangents,
                        PointFn&& point) {
  const IntegrationTable& t = body.points;
  const std::vector<int>& cell = body.strain_cells.point_cell;
  for (int s = 0; s < t.size(); ++s)
    if (cell.empty() || cell[s] < 0) point(s, plain_point_terms(*body.law, displacement_gradient(t, s, r), mode, tangents));
}

/// Calls `point(s, terms)` for every integration point of the body (plain or enhanced, see
/// forces/enhanced_strain.hpp) and, after the points of each strain cell, `cell(c, modes)`.
template <class PointFn, class CellFn>
void visit_points(const Body& body, const FrameRotations& r, GeometricStiffness mode, bool tangents,
                  PointFn&& point, CellFn&& cell) {
  visit_plain_points(body, r, mode, tangents, point);
  const StrainCells& cells = body.strain_cells;
  std::vector<CellPointInput> input;
  CellModes modes;
  for (int c = 0; c < cells.size(); ++c) {
    gather_cell_inputs(body, c, r, input);
    solve_cell_modes(*body.law, input, mode, tangents, modes);
    for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) point(cells.point[k], modes.points[k - cells.offset[c]]);
    cell(c, modes);
  }
}

/// Adds the Hessian of one integration point to the block matrix.
void add_point_hessian(const IntegrationTable& t, int s, const FrameRotations& r, const PointTerms& terms,
                       GeometricStiffness mode, const int* pair_block, BlockSparseMatrix& K,
                       std::vector<Mat96>& B, std::vector<Mat96>& AB) {
  const int first = t.begin(s);
  const int n = t.end(s) - first;
  const double volume = t.volume[s];
  B.resize(n);
  AB.resize(n);
  // lazyProduct: coefficient-based products. For these fixed sizes (9x9 by 9x6, 6x9 by 9x6) Eigen's
  // default picks its GEMM path, whose operand packing took a third of a step (perf, Table 3's
  // beam with the default model).
  for (int k = 0; k < n; ++k) {
    B[k] = entry_jacobian(t, first + k, r);
    AB[k].noalias() = volume * terms.A.lazyProduct(B[k]);
  }
  for (int k = 0; k < n; ++k)
    for (int l = 0; l < n; ++l) K.block(pair_block[k * n + l]).noalias() += B[k].transpose().lazyProduct(AB[l]);
  if (mode == GeometricStiffness::Off) return;
  for (int k = 0; k < n; ++k) {
    const int e = first + k;
    K.block(pair_block[k * n + k]).bottomRightCorner<3, 3>() += entry_geometric_block(
        lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[t.frame[e]], terms.P, volume, mode);
  }
}

/// \f$K_{\alpha q}\f$ of a cell, one 3x6 block per frame of the cell.
std::vector<Mat36> mode_frame_coupling(const Body& body, int c, const CellModes& modes, const FrameRotations& r) {
  const IntegrationTable& t = body.points;
  const StrainCells& cells = body.strain_cells;
  std::vector<Mat36> coupling(cells.frames_of(c), Mat36::Zero());
  for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
    const int s = cells.point[k];
    const Eigen::Matrix<double, 3, 9> AT = t.volume[s] * modes.points[k - cells.offset[c]].A_q_alpha.transpose();
    for (int e = t.begin(s); e < t.end(s); ++e) coupling[cells.slot[e]].noalias() += AT * entry_jacobian(t, e, r);
  }
  return coupling;
}

/// vec(dF) of point s for the generalised displacement x.
Vec9 point_variation(const IntegrationTable& t, int s, const FrameRotations& r, const VecX& x) {
  Vec9 dF = Vec9::Zero();
  for (int e = t.begin(s); e < t.end(s); ++e) {
    const int i = t.frame[e];
    kernel::add_entry_variation(lever_arm(t, e, r).data(), t.gradient[e].data(), t.weight[e], r.relative[i].data(),
                                x.data() + 6 * i, dF.data());
  }
  return dF;
}

/// y += B^T vec(Q) over the entries of point s.
void add_point_force(const IntegrationTable& t, int s, const FrameRotations& r, const Mat3& Q, VecX& y) {
  for (int e = t.begin(s); e < t.end(s); ++e) {
    const int i = t.frame[e];
    y.segment<6>(6 * i) +=
        deformation_gradient_jacobian_transpose(lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[i], Q);
  }
}

}  // namespace

void apply_elastic_hessian(const Model& model, const State& /*state*/, const FrameRotations& r,
                           GeometricStiffness mode, const VecX& x, VecX& y, int only_body) {
  if (mode == GeometricStiffness::Full)
    throw std::invalid_argument("matrix-free stiffness is symmetric: use geometric_stiffness symmetric or off");
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!selects(only_body, b)) continue;
    const Body& body = model.bodies[b];
    const IntegrationTable& t = body.points;
    const StrainCells& cells = body.strain_cells;
    auto point = [&](int s, const PointTerms& terms) {
      const Vec9 dP_vec = t.volume[s] * terms.A * point_variation(t, s, r, x);
      add_point_force(t, s, r, Eigen::Map<const Mat3>(dP_vec.data()), y);
      if (mode == GeometricStiffness::Off) return;
      for (int e = t.begin(s); e < t.end(s); ++e) {
        const int i = t.frame[e];
        y.segment<3>(6 * i + 3) += t.volume[s] *
            rotational_geometric_block(lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[i], terms.P) *
            x.segment<3>(6 * i + 3);
      }
    };
    auto cell = [&](int c, const CellModes& modes) {
      Vec3 z = Vec3::Zero();
      for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
        const int s = cells.point[k];
        z += t.volume[s] * modes.points[k - cells.offset[c]].A_q_alpha.transpose() * point_variation(t, s, r, x);
      }
      const Vec3 w = modes.K_alpha_alpha.ldlt().solve(z);
      for (int k = cells.offset[c]; k < cells.offset[c + 1]; ++k) {
        const int s = cells.point[k];
        const Vec9 q = -t.volume[s] * modes.points[k - cells.offset[c]].A_q_alpha * w;
        add_point_force(t, s, r, Eigen::Map<const Mat3>(q.data()), y);
      }
    };
    visit_points(body, r, mode, true, point, cell);
  }
}

void add_elastic_hessian_diagonal(const Model& model, const State& /*state*/, const FrameRotations& r,
                                  GeometricStiffness mode, std::vector<Mat6>& blocks, int only_body) {
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!selects(only_body, b)) continue;
    const Body& body = model.bodies[b];
    const IntegrationTable& t = body.points;
    const StrainCells& cells = body.strain_cells;
    auto point = [&](int s, const PointTerms& terms) {
      for (int e = t.begin(s); e < t.end(s); ++e) {
        const int i = t.frame[e];
        const Mat96 B = entry_jacobian(t, e, r);
        blocks[i].noalias() += t.volume[s] * B.transpose().lazyProduct(terms.A.lazyProduct(B).eval());
        if (mode != GeometricStiffness::Off)
          blocks[i].bottomRightCorner<3, 3>() += t.volume[s] *
              rotational_geometric_block(lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[i], terms.P);
      }
    };
    auto cell = [&](int c, const CellModes& modes) {
      const std::vector<Mat36> coupling = mode_frame_coupling(body, c, modes, r);
      const Eigen::LDLT<Mat3> factor(modes.K_alpha_alpha);
      for (int k = 0; k < cells.frames_of(c); ++k)
        blocks[cells.frame[cells.frame_offset[c] + k]].noalias() -= coupling[k].transpose() * factor.solve(coupling[k]);
    };
    visit_points(body, r, mode, true, point, cell);
  }
}

std::vector<std::vector<PointStress>> evaluate_point_stresses(const Model& model, const State& /*state*/,
                                                             const FrameRotations& rotations) {
  std::vector<std::vector<PointStress>> out(model.bodies.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    out[b].resize(body.points.size());
    visit_points(body, rotations, GeometricStiffness::Symmetric, false,
                 [&](int s, const PointTerms& terms) { out[b][s] = terms.stress; }, [](int, const CellModes&) {});
  }
  return out;
}

void evaluate_elasticity(const Model& model, const State& state, const FrameRotations& r,
                         const PotentialRequest& request, int only_body) {
  ForceScratch scratch;
  evaluate_elasticity(model, state, r, request, only_body, scratch);
}

void evaluate_elasticity(const Model& model, const State& /*state*/, const FrameRotations& r,
                         const PotentialRequest& request, int only_body, ForceScratch& scratch) {
  PointJacobians& jacobians = scratch.get<PointJacobians>();
  std::vector<Mat96>& B = jacobians.B;
  std::vector<Mat96>& AB = jacobians.AB;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!selects(only_body, b)) continue;
    const Body& body = model.bodies[b];
    const IntegrationTable& t = body.points;
    const bool tangents = request.hessian != nullptr;
    const StencilBlocks* point_blocks = nullptr;
    if (tangents && t.size() > 0) point_blocks = &request.pattern->blocks({StencilKind::IntegrationPoints, static_cast<int>(b)});
    auto point = [&](int s, const PointTerms& terms) {
      const double v = t.volume[s];
      if (request.energy) *request.energy += v * terms.stress.energy_density;
      if (request.gradient) {
        for (int e = t.begin(s); e < t.end(s); ++e) {
          const int i = t.frame[e];
          const Vec6 contribution = v * deformation_gradient_jacobian_transpose(
                                           lever_arm(t, e, r), t.gradient[e], t.weight[e], r.relative[i], terms.P);
          request.gradient->segment<6>(6 * i) += contribution;
          if (request.gradient_magnitude) request.gradient_magnitude->segment<6>(6 * i) += contribution.cwiseAbs();
        }
      }
      if (tangents) {
        add_point_hessian(t, s, r, terms, request.geometric, point_blocks->of(s), *request.hessian, B, AB);
      }
    };
    // The plain points here, the strain cells' points cell by cell on threads (cell_elasticity.hpp).
    visit_plain_points(body, r, request.geometric, tangents, point);
    evaluate_cell_elasticity(model, static_cast<int>(b), r, request, scratch);
  }
}

}  // namespace fascia
