#pragma once
/// @file
/// The potentials of a model, in the order they are evaluated, and the pattern they are assembled
/// on. The MechanicalSystem (solve/mechanical_system.hpp) is this list; summary.json's energies are
/// taken from it.

#include <memory>
#include <string>
#include <vector>

#include "fascia/assembly/potential.hpp"

namespace fascia {

struct Model;

using PotentialList = std::vector<std::unique_ptr<Potential>>;
/// One workspace per potential of a list, in the list's order (Potential::make_workspace).
using PotentialWorkspaces = std::vector<std::unique_ptr<PotentialWorkspace>>;

/// The model's potentials: with `threaded`, one threaded kernel for the frame bodies it covers
/// (forces/parallel_elasticity.hpp); the frame elasticity of the other frame bodies; the gauge
/// stabilisation of those that have one; the FEM bodies; the shell bodies; the external loads.
/// Per term, bodies in model order. The order fixes the order of the sums, and so the rounding.
PotentialList make_potentials(const Model& model, bool threaded);

/// The pattern of the potentials' stencils and of the consistent mass (forces/mass.hpp); binds
/// every potential to it.
AssemblyPattern assemble_pattern(const Model& model, PotentialList& potentials);

/// The workspaces of bound potentials (after assemble_pattern).
PotentialWorkspaces make_workspaces(const PotentialList& potentials);

/// The pattern of the model's potentials on the reference path, for code that calls the force
/// functions of forces/, fem/ and shell/ directly (tests, tools).
AssemblyPattern build_assembly_pattern(const Model& model);

/// One term of the total potential energy.
struct PotentialEnergy {
  std::string name;  ///< Potential::name()
  int body = -1;     ///< Potential::body()
  EnergyPart part = EnergyPart::Internal;
  double energy = 0.0;
};

/// The energy of each potential at `at`, each with its workspace.
std::vector<PotentialEnergy> potential_energies(const PotentialList& potentials, PotentialWorkspaces& workspaces,
                                                const PotentialState& at);

}  // namespace fascia
