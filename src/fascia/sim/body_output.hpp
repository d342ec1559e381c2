#pragma once
/// @file
/// What a body looks like at a state, as VTK grids for ParaView: its skinned surface (with
/// displacement and von Mises stress; shells: displacement only), its frames (with their three
/// axes as vectors, for glyphs) and its integration points (Green strain, second Piola-Kirchhoff stress, von Mises, volume).

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/io/vtk_writer.hpp"
#include "fascia/model/model.hpp"
#include "fascia/model/state.hpp"

namespace fascia {

VtuData surface_output(const Model& model, int body, const State& state, const FrameRotations& rotations);
VtuData frames_output(const Model& model, int body, const State& state, const FrameRotations& rotations);
VtuData points_output(const Model& model, int body, const State& state, const FrameRotations& rotations);

/// Von Mises stress of the Cauchy stress \f$\sigma = J^{-1} F S F^T\f$.
double cauchy_von_mises(const Mat3& F, const Mat3& S);

}  // namespace fascia
