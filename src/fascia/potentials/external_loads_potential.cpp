#include "fascia/forces/external_loads.hpp"
#include "fascia/model/model.hpp"
#include "fascia/potentials/force_potentials.hpp"

namespace fascia {

namespace {

/// The loads' potential \f$V_{ext}(q; \lambda)\f$. Its Hessian has rotational diagonal blocks only
/// (a force at a lever arm turns with its frame): the diagonal blocks of the pattern hold it.
class ExternalLoadsPotential final : public Potential {
 public:
  explicit ExternalLoadsPotential(const Model& model) : m_frames(model.frame_count()) {}

  std::string_view name() const override { return "external_loads"; }
  int body() const override { return -1; }
  EnergyPart part() const override { return EnergyPart::External; }

  void declare_stencils(PatternBuilder& /*pattern*/) const override {}

  /// The diagonal blocks of the loads' stiffness, and their product with a vector.
  struct Workspace final : PotentialWorkspace {
    BlockSparseMatrix diagonal;
    VecX product;
  };

  std::unique_ptr<PotentialWorkspace> make_workspace() const override {
    auto work = std::make_unique<Workspace>();
    work->diagonal.build_pattern(m_frames, {});
    return work;
  }

  void evaluate(const PotentialState& at, const PotentialRequest& request, PotentialWorkspace& /*work*/) const override {
    ExternalRequest ex;
    ex.load_factor = at.load_factor;
    ex.energy = request.energy;
    ex.gradient = request.gradient;
    ex.hessian = request.hessian;
    ex.geometric = request.geometric;
    evaluate_external_loads(at.model, at.state, at.rotations, ex);
  }

  void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y,
                     PotentialWorkspace& work) const override {
    Workspace& w = workspace_of<Workspace>(work);
    diagonal_stiffness(at, mode, w).multiply(x, w.product);
    y += w.product;
  }

  void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks,
                            PotentialWorkspace& work) const override {
    const BlockSparseMatrix& k = diagonal_stiffness(at, mode, workspace_of<Workspace>(work));
    for (int i = 0; i < k.frame_count(); ++i) blocks[static_cast<std::size_t>(i)] += k.block(k.block_index(i, i));
  }

 private:
  const BlockSparseMatrix& diagonal_stiffness(const PotentialState& at, GeometricStiffness mode, Workspace& w) const {
    w.diagonal.set_zero();
    ExternalRequest ex;
    ex.load_factor = at.load_factor;
    ex.hessian = &w.diagonal;
    ex.geometric = mode;
    evaluate_external_loads(at.model, at.state, at.rotations, ex);
    return w.diagonal;
  }

  int m_frames;
};

}  // namespace

std::unique_ptr<Potential> make_external_loads_potential(const Model& model) {
  return std::make_unique<ExternalLoadsPotential>(model);
}

}  // namespace fascia
