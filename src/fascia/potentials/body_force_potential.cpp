// The potentials of the force models that act on one body: the frame elasticity (with its
// Poisson modes), the gauge stabilisation, the FEM and the shell elements. Each is the same
// class over a table of four functions, which forward to the force code of forces/.

#include "fascia/forces/fem_forces.hpp"
#include "fascia/forces/frame_elasticity.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/forces/shell_forces.hpp"
#include "fascia/model/body_stencils.hpp"
#include "fascia/potentials/force_potentials.hpp"
#include "fascia/shell/shell_body.hpp"

namespace fascia {

namespace {

/// What a force model of one body provides.
struct BodyForce {
  std::string_view name;
  void (*declare)(const Body& body, int b, PatternBuilder& pattern);
  void (*evaluate)(const PotentialState& at, const PotentialRequest& request, int b, ForceScratch& scratch);
  void (*apply)(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y, int b, ForceScratch& scratch);
  void (*diagonal)(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks, int b,
                   ForceScratch& scratch);
};

class BodyForcePotential final : public Potential {
 public:
  BodyForcePotential(const Model& model, int body, const BodyForce& force) : m_model(model), m_body(body), m_force(force) {}

  std::string_view name() const override { return m_force.name; }
  int body() const override { return m_body; }
  void declare_stencils(PatternBuilder& pattern) const override {
    m_force.declare(m_model.bodies[static_cast<std::size_t>(m_body)], m_body, pattern);
  }
  /// The force functions' work storage.
  struct Workspace final : PotentialWorkspace {
    ForceScratch scratch;
  };

  std::unique_ptr<PotentialWorkspace> make_workspace() const override { return std::make_unique<Workspace>(); }

  void evaluate(const PotentialState& at, const PotentialRequest& request, PotentialWorkspace& work) const override {
    m_force.evaluate(at, request, m_body, scratch(work));
  }
  void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y,
                     PotentialWorkspace& work) const override {
    m_force.apply(at, mode, x, y, m_body, scratch(work));
  }
  void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks,
                            PotentialWorkspace& work) const override {
    m_force.diagonal(at, mode, blocks, m_body, scratch(work));
  }

 private:
  const Model& m_model;
  int m_body;
  const BodyForce& m_force;

  static ForceScratch& scratch(PotentialWorkspace& work) { return workspace_of<Workspace>(work).scratch; }
};

void declare_points(const Body& body, int b, PatternBuilder& pattern) {
  pattern.declare({StencilKind::IntegrationPoints, b}, [&] { return point_stencils(body.points); });
}

const BodyForce kFrameElasticity = {
    "frame_elasticity",
    [](const Body& body, int b, PatternBuilder& pattern) {
      declare_points(body, b, pattern);
      if (!body.strain_cells.empty())
        pattern.declare({StencilKind::StrainCells, b}, [&] { return cell_stencils(body.strain_cells); });
    },
    [](const PotentialState& at, const PotentialRequest& rq, int b, ForceScratch& scratch) { evaluate_elasticity(at.model, at.state, at.rotations, rq, b, scratch); },
    [](const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y, int b, ForceScratch& /*scratch*/) {
      apply_elastic_hessian(at.model, at.state, at.rotations, mode, x, y, b);
    },
    [](const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks, int b, ForceScratch& /*scratch*/) {
      add_elastic_hessian_diagonal(at.model, at.state, at.rotations, mode, blocks, b);
    }};

const BodyForce kGaugeStabilization = {
    "gauge_stabilization", declare_points,
    [](const PotentialState& at, const PotentialRequest& rq, int b, ForceScratch& scratch) {
      evaluate_gauge_stabilization(at.model, at.state, at.rotations, rq, b, scratch);
    },
    [](const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y, int b, ForceScratch& /*scratch*/) {
      apply_gauge_stabilization_hessian(at.model, at.state, at.rotations, mode, x, y, b);
    },
    [](const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks, int b, ForceScratch& /*scratch*/) {
      add_gauge_stabilization_diagonal(at.model, at.state, at.rotations, mode, blocks, b);
    }};

const BodyForce kFemElasticity = {
    "fem_elasticity",
    [](const Body& body, int b, PatternBuilder& pattern) {
      pattern.declare({StencilKind::Elements, b}, [&] { return fem_element_stencils(*body.fem); });
    },
    [](const PotentialState& at, const PotentialRequest& rq, int b, ForceScratch& scratch) { evaluate_fem_elasticity(at.model, at.state, rq, b, scratch); },
    [](const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y, int b, ForceScratch& /*scratch*/) {
      apply_fem_hessian(at.model, at.state, mode, x, y, b);
    },
    [](const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks, int b, ForceScratch& /*scratch*/) {
      add_fem_hessian_diagonal(at.model, at.state, mode, blocks, b);
    }};

const BodyForce kShellElasticity = {
    "shell_elasticity",
    [](const Body& body, int b, PatternBuilder& pattern) {
      pattern.declare({StencilKind::Elements, b}, [&] { return shell_element_stencils(*body.shell); });
    },
    [](const PotentialState& at, const PotentialRequest& rq, int b, ForceScratch& scratch) { evaluate_shell_elasticity(at.model, at.state, rq, b, scratch); },
    [](const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y, int b, ForceScratch& scratch) {
      apply_shell_hessian(at.model, at.state, mode, x, y, b, scratch);
    },
    [](const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& blocks, int b, ForceScratch& scratch) {
      add_shell_hessian_diagonal(at.model, at.state, mode, blocks, b, scratch);
    }};

}  // namespace

std::unique_ptr<Potential> make_frame_elasticity_potential(const Model& model, int body) {
  return std::make_unique<BodyForcePotential>(model, body, kFrameElasticity);
}

std::unique_ptr<Potential> make_gauge_stabilization_potential(const Model& model, int body) {
  return std::make_unique<BodyForcePotential>(model, body, kGaugeStabilization);
}

std::unique_ptr<Potential> make_fem_elasticity_potential(const Model& model, int body) {
  return std::make_unique<BodyForcePotential>(model, body, kFemElasticity);
}

std::unique_ptr<Potential> make_shell_elasticity_potential(const Model& model, int body) {
  return std::make_unique<BodyForcePotential>(model, body, kShellElasticity);
}

}  // namespace fascia
