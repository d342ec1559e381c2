#pragma once
/// @file
/// Tissue bodies built directly (no scene) for the tissue tests.

#include <memory>
#include <string>

#include "fascia/material/constitutive_law.hpp"
#include "fascia/builders/tissue_builder.hpp"

namespace fascia::test {

/// A tissue filling a primitive: Poisson radius r for the frames, r / 2.5 for the points.
inline TissueDefinition tissue_of(const Primitive& shape, double r, const std::string& shape_function = "mls",
                                  std::uint64_t seed = 7) {
  TissueDefinition def;
  def.name = "tissue";
  def.domain = primitive_domain(shape);
  def.geometry = shape;
  def.frame_radius = r;
  def.frame_seed = seed;
  def.point_seed = seed + 1;
  def.shape_function = shape_function_kind(shape_function).value();
  def.law = std::make_shared<SaintVenantKirchhoff>(6000.0, 0.3);
  def.density = 1000.0;
  return def;
}

}  // namespace fascia::test
