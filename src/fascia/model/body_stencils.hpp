#pragma once
/// @file
/// The stencils of a frame body (assembly/stencils.hpp): each integration point couples its
/// neighbour frames; each strain cell (its condensed Poisson modes) the frames of its points.

#include "fascia/assembly/stencils.hpp"
#include "fascia/shape/skinning_table.hpp"
#include "fascia/model/strain_cells.hpp"

namespace fascia {

inline StencilTable point_stencils(const IntegrationTable& t) { return {t.offset, t.frame}; }

inline StencilTable cell_stencils(const StrainCells& cells) { return {cells.frame_offset, cells.frame}; }

}  // namespace fascia
