#pragma once
/// @file
/// The potentials of Fascia's force models (assembly/potential.hpp), one per term and body; each
/// wraps the force code of its folder (forces/, fem/, shell/). potential_list.hpp puts them
/// together for a model.

#include <memory>
#include <vector>

#include "fascia/assembly/potential.hpp"

namespace fascia {

struct Model;

/// The frame elasticity of a frame body's integration points, with the Poisson modes of its
/// strain cells (forces/frame_elasticity.hpp), on the reference path.
std::unique_ptr<Potential> make_frame_elasticity_potential(const Model& model, int body);
/// The gauge stabilisation of a frame body (forces/gauge_stabilization.hpp).
std::unique_ptr<Potential> make_gauge_stabilization_potential(const Model& model, int body);
/// The elements of an FEM body (fem/fem_forces.hpp).
std::unique_ptr<Potential> make_fem_elasticity_potential(const Model& model, int body);
/// The triangles of a shell body (shell/shell_forces.hpp).
std::unique_ptr<Potential> make_shell_elasticity_potential(const Model& model, int body);
/// The penalty tie of model.interfaces[index] (builders/tissue_interface.hpp).
std::unique_ptr<Potential> make_interface_penalty_potential(const Model& model, int index);
/// The springs that grab bodies while the simulation runs (Model::grabs); their targets are read
/// from the model at every evaluation. Part External: the work of the hand that pulls.
std::unique_ptr<Potential> make_grab_springs_potential(const Model& model);
/// Gravity, point and frame forces, pressure, scaled by the load factor (forces/external_loads.hpp).
std::unique_ptr<Potential> make_external_loads_potential(const Model& model);
/// The frame elasticity and gauge stabilisation of the bodies that the threaded kernel covers
/// (forces/parallel_elasticity.hpp): the same terms as the two above, batched and threaded.
/// It covers the bodies for which kernel_handles_body (forces/elastic_tables.hpp) is true.
std::unique_ptr<Potential> make_threaded_frame_potential(const Model& model);

}  // namespace fascia
