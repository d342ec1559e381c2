/// @file
/// Trilinear interpolation on a regular frame grid (SPEC section 6).
///
/// In the cell of p, with local coordinates \f$u_k \in [0, 1]\f$ along the d non-degenerate axes,
/// the corner with offsets \f$b \in \{0, 1\}^d\f$ has weight
/// \f$w_b = \prod_k \hat N_{b_k}(u_k)\f$, \f$\hat N_0(u) = 1 - u\f$, \f$\hat N_1(u) = u\f$, and gradient
/// \f$\nabla w_b = \sum_k \hat N_{b_k}'(u_k) \prod_{j \ne k} \hat N_{b_j}(u_j) \, a_k / h_k\f$.
/// Degenerate axes contribute a factor 1 and no gradient: 8 neighbours in a volume, 4 on a
/// sheet (in-plane gradients), 2 on a rod (gradients along the rod). Points outside the grid are
/// given the nearest cell, whose polynomial is extrapolated (see locate_cell).

#include <memory>
#include <string>
#include <vector>

#include "fascia/shape/grid_cell.hpp"
#include "fascia/shape/shape_factory.hpp"

namespace fascia {
namespace {

/// 1D hat function of a cell corner: 1 - u (offset 0) or u (offset 1).
double hat(int offset, double u) { return offset == 0 ? 1.0 - u : u; }
/// Its derivative: -1 or +1.
double hat_derivative(int offset) { return offset == 0 ? -1.0 : 1.0; }

class TrilinearShape final : public ShapeFunction {
 public:
  explicit TrilinearShape(const FrameGrid& grid) : grid_(grid) { validate_grid(grid_); }

  void evaluate(const Vec3& p, std::vector<Neighbour>& out) const override {
    out.clear();
    const GridCell cell = locate_cell(grid_, p);
    const int d = cell.dimension;
    for (int corner = 0; corner < (1 << d); ++corner) {
      std::array<int, 3> offset{};
      for (int k = 0; k < d; ++k) offset[k] = (corner >> k) & 1;
      double weight = 1.0;
      std::array<double, 3> local_gradient{};
      for (int k = 0; k < d; ++k) {
        weight *= hat(offset[k], cell.u[k]);
        double dk = hat_derivative(offset[k]);
        for (int j = 0; j < d; ++j) {
          if (j != k) dk *= hat(offset[j], cell.u[j]);
        }
        local_gradient[k] = dk;
      }
      out.push_back({corner_frame(grid_, cell, offset), weight,
                     local_to_world_gradient(grid_, cell, local_gradient)});
    }
  }

  std::string name() const override { return "trilinear"; }

 private:
  FrameGrid grid_;
};

}  // namespace

std::unique_ptr<ShapeFunction> make_trilinear(const FrameGrid& grid) {
  return std::make_unique<TrilinearShape>(grid);
}

}  // namespace fascia
