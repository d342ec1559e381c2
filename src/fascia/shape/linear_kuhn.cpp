/// @file
/// Linear interpolation on the Kuhn (Freudenthal) split of the grid cells (SPEC section 6).
///
/// In a cell with local coordinates u over the d non-degenerate axes, sort them in descending
/// order \f$u_{p_1} \ge u_{p_2} \ge \dots \ge u_{p_d}\f$ (ties broken by the lower axis first). The
/// point lies in the simplex with vertices \f$v_0 = 0\f$, \f$v_k = e_{p_1} + \dots + e_{p_k}\f$,
/// whose barycentric weights are \f$\lambda_0 = 1 - u_{p_1}\f$,
/// \f$\lambda_k = u_{p_k} - u_{p_{k+1}}\f$, \f$\lambda_d = u_{p_d}\f$, with gradients constant per
/// simplex: \f$-e_{p_1}\f$, \f$e_{p_k} - e_{p_{k+1}}\f$, \f$e_{p_d}\f$ (scaled by 1 / spacing). A cube
/// splits into 6 tetrahedra, a square into 2 triangles, a rod cell is one segment. The same
/// ordering in every cell makes the split conforming. Points outside the grid extrapolate the
/// nearest cell's simplex (see locate_cell).

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "fascia/shape/grid_cell.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {
namespace {

class LinearKuhnShape final : public ShapeFunction {
 public:
  explicit LinearKuhnShape(const FrameGrid& grid) : grid_(grid) { validate_grid(grid_); }

  void evaluate(const Vec3& p, std::vector<Neighbour>& out) const override {
    out.clear();
    const GridCell cell = locate_cell(grid_, p);
    const int d = cell.dimension;
    // Local axes by descending coordinate; stable_sort keeps the lower axis first on ties.
    std::array<int, 3> order{0, 1, 2};
    std::stable_sort(order.begin(), order.begin() + d,
                     [&](int a, int b) { return cell.u[a] > cell.u[b]; });
    std::array<int, 3> offset{};
    for (int k = 0; k <= d; ++k) {
      if (k > 0) offset[order[k - 1]] = 1;  // vertex v_k = e_p1 + ... + e_pk
      const double upper = k == 0 ? 1.0 : cell.u[order[k - 1]];
      const double lower = k == d ? 0.0 : cell.u[order[k]];
      std::array<double, 3> local_gradient{};
      if (k > 0) local_gradient[order[k - 1]] += 1.0;
      if (k < d) local_gradient[order[k]] -= 1.0;
      out.push_back({corner_frame(grid_, cell, offset), upper - lower,
                     local_to_world_gradient(grid_, cell, local_gradient)});
    }
  }

  std::string name() const override { return "linear"; }

 private:
  FrameGrid grid_;
};

}  // namespace

std::unique_ptr<ShapeFunction> make_linear(const FrameGrid& grid) {
  return std::make_unique<LinearKuhnShape>(grid);
}

}  // namespace fascia
