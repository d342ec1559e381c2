#pragma once
/// @file
/// The frame elasticity of a body's strain cells (points with condensed Poisson modes,
/// forces/enhanced_strain.hpp), cell by cell on OpenMP threads.
///
/// All points of a cell see the frames of the cell (forces/frame_elasticity.hpp's B matrices,
/// one 9 x 6 block per frame), so a cell is evaluated as one dense element: its modes solved,
/// then its energy, its gradient on the cell's frames and its 6nf x 6nf Hessian, condensation
/// included, in local storage. The cells of a chunk are evaluated in parallel into per-cell
/// results and then added to the request's outputs in cell order on the calling thread: the
/// sums do not depend on the number of threads. Same quantities as the point-by-point
/// evaluation (frame_elasticity.cpp), in another order of summation (round-off).

#include "fascia/assembly/potential.hpp"
#include "fascia/forces/force_scratch.hpp"
#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/model/model.hpp"

namespace fascia {

/// Adds the energy, gradient, gradient magnitude and Hessian (per the request) of the points of
/// body `b`'s strain cells; the Hessian through the body's StrainCells stencils.
void evaluate_cell_elasticity(const Model& model, int b, const FrameRotations& rotations,
                              const PotentialRequest& request, ForceScratch& scratch);

}  // namespace fascia
