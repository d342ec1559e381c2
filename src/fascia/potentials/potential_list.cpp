#include "fascia/potentials/potential_list.hpp"

#include <algorithm>

#include "fascia/forces/elastic_tables.hpp"
#include "fascia/forces/gauge_stabilization.hpp"
#include "fascia/forces/mass.hpp"
#include "fascia/model/model.hpp"
#include "fascia/potentials/force_potentials.hpp"

namespace fascia {

PotentialList make_potentials(const Model& model, bool threaded) {
  const int bodies = static_cast<int>(model.bodies.size());
  std::vector<char> covered(static_cast<std::size_t>(bodies), 0);
  if (threaded)
    for (int b = 0; b < bodies; ++b) covered[b] = kernel_handles_body(model, b);
  PotentialList list;
  if (std::find(covered.begin(), covered.end(), 1) != covered.end()) list.push_back(make_threaded_frame_potential(model));
  for (int b = 0; b < bodies; ++b)
    if (!covered[b] && model.bodies[b].points.size() > 0) list.push_back(make_frame_elasticity_potential(model, b));
  for (int b = 0; b < bodies; ++b)
    if (!covered[b] && model.bodies[b].points.size() > 0 && stabilization_stiffness(model.bodies[b]) != 0.0)
      list.push_back(make_gauge_stabilization_potential(model, b));
  for (int b = 0; b < bodies; ++b)
    if (model.bodies[b].fem) list.push_back(make_fem_elasticity_potential(model, b));
  for (int b = 0; b < bodies; ++b)
    if (model.bodies[b].shell) list.push_back(make_shell_elasticity_potential(model, b));
  for (int k = 0; k < static_cast<int>(model.interfaces.size()); ++k) list.push_back(make_interface_penalty_potential(model, k));
  list.push_back(make_external_loads_potential(model));
  if (model.grabs.size() > 0) list.push_back(make_grab_springs_potential(model));
  return list;
}

AssemblyPattern assemble_pattern(const Model& model, PotentialList& potentials) {
  PatternBuilder builder(model.frame_count());
  for (const auto& p : potentials) p->declare_stencils(builder);
  declare_mass_stencils(model, builder);
  AssemblyPattern pattern = builder.build();
  for (const auto& p : potentials) p->bind(pattern);
  return pattern;
}

AssemblyPattern build_assembly_pattern(const Model& model) {
  PotentialList potentials = make_potentials(model, false);
  return assemble_pattern(model, potentials);
}

PotentialWorkspaces make_workspaces(const PotentialList& potentials) {
  PotentialWorkspaces workspaces;
  for (const auto& p : potentials) workspaces.push_back(p->make_workspace());
  return workspaces;
}

std::vector<PotentialEnergy> potential_energies(const PotentialList& potentials, PotentialWorkspaces& workspaces,
                                                const PotentialState& at) {
  std::vector<PotentialEnergy> out;
  for (std::size_t k = 0; k < potentials.size(); ++k) {
    const Potential& p = *potentials[k];
    double e = 0.0;
    PotentialRequest rq;
    rq.energy = &e;
    p.evaluate(at, rq, *workspaces[k]);
    out.push_back({std::string(p.name()), p.body(), p.part(), e});
  }
  return out;
}

}  // namespace fascia
