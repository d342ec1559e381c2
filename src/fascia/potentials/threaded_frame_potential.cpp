#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/parallel_elasticity.hpp"
#include "fascia/model/body_stencils.hpp"
#include "fascia/potentials/force_potentials.hpp"

namespace fascia {

namespace {

/// Frame elasticity and gauge stabilisation of several bodies in one threaded, allocation-free
/// kernel. Its flat tables are built on the pattern (bind), so the kernel starts there.
class ThreadedFramePotential final : public Potential {
 public:
  explicit ThreadedFramePotential(const Model& model) : m_model(model) {}

  std::string_view name() const override { return "frame_elasticity_threaded"; }
  int body() const override { return -1; }

  void declare_stencils(PatternBuilder& pattern) const override {
    for (int b = 0; b < static_cast<int>(m_model.bodies.size()); ++b)
      if (kernel_handles_body(m_model, b))
        pattern.declare({StencilKind::IntegrationPoints, b}, [&] { return point_stencils(m_model.bodies[b].points); });
  }

  void bind(const AssemblyPattern& pattern) override { m_kernel = std::make_unique<ParallelElasticity>(m_model, pattern); }

  struct Workspace final : PotentialWorkspace {
    explicit Workspace(ElasticWorkspace w) : kernel(std::move(w)) {}
    ElasticWorkspace kernel;
  };

  std::unique_ptr<PotentialWorkspace> make_workspace() const override {
    return std::make_unique<Workspace>(m_kernel->make_workspace());
  }

  void evaluate(const PotentialState& at, const PotentialRequest& request, PotentialWorkspace& work) const override {
    m_kernel->evaluate(at.rotations, request, workspace_of<Workspace>(work).kernel);
  }
  void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y,
                     PotentialWorkspace& work) const override {
    m_kernel->apply_hessian(at.rotations, mode, x, y, workspace_of<Workspace>(work).kernel);
  }
  void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks,
                            PotentialWorkspace& work) const override {
    m_kernel->add_hessian_diagonal(at.rotations, mode, blocks, workspace_of<Workspace>(work).kernel);
  }

 private:
  const Model& m_model;
  std::unique_ptr<const ParallelElasticity> m_kernel;  ///< made by bind, on the pattern
};

}  // namespace

std::unique_ptr<Potential> make_threaded_frame_potential(const Model& model) {
  return std::make_unique<ThreadedFramePotential>(model);
}

}  // namespace fascia
