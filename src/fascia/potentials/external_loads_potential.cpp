#include "fascia/forces/external_loads.hpp"
#include "fascia/model/model.hpp"
#include "fascia/potentials/force_potentials.hpp"

namespace fascia {

namespace {

/// The loads' potential \f$V_{ext}(q; \lambda)\f$. Its Hessian has rotational diagonal blocks only
/// (a force at a lever arm turns with its frame): the diagonal blocks of the pattern hold it.
class ExternalLoadsPotential final : public Potential {
 public:
  explicit ExternalLoadsPotential(const Model& model) { m_diagonal.build_pattern(model.frame_count(), {}); }

  std::string_view name() const override { return "external_loads"; }
  int body() const override { return -1; }
  EnergyPart part() const override { return EnergyPart::External; }

  void declare_stencils(PatternBuilder& /*pattern*/) const override {}

  void evaluate(const PotentialState& at, const PotentialRequest& request) const override {
    ExternalRequest ex;
    ex.load_factor = at.load_factor;
    ex.energy = request.energy;
    ex.gradient = request.gradient;
    ex.hessian = request.hessian;
    ex.geometric = request.geometric;
    evaluate_external_loads(at.model, at.state, at.rotations, ex);
  }

  void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y) const override {
    diagonal_stiffness(at, mode).multiply(x, m_product);
    y += m_product;
  }

  void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks) const override {
    const BlockSparseMatrix& k = diagonal_stiffness(at, mode);
    for (int i = 0; i < k.frame_count(); ++i) blocks[static_cast<std::size_t>(i)] += k.block(k.block_index(i, i));
  }

 private:
  const BlockSparseMatrix& diagonal_stiffness(const PotentialState& at, GeometricStiffness mode) const {
    m_diagonal.set_zero();
    ExternalRequest ex;
    ex.load_factor = at.load_factor;
    ex.hessian = &m_diagonal;
    ex.geometric = mode;
    evaluate_external_loads(at.model, at.state, at.rotations, ex);
    return m_diagonal;
  }

  // Work storage kept between calls, so that a time loop does not allocate.
  mutable BlockSparseMatrix m_diagonal;
  mutable VecX m_product;
};

}  // namespace

std::unique_ptr<Potential> make_external_loads_potential(const Model& model) {
  return std::make_unique<ExternalLoadsPotential>(model);
}

}  // namespace fascia
