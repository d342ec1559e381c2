#pragma once
/// @file
/// Shape functions of the frame-based model (SPEC section 6): for a rest-space point
/// \f$\bar p\f$ they give the neighbour frames \f$i \in N(\bar p)\f$, the weights
/// \f$w_i(\bar p)\f$ and their rest-space gradients \f$\nabla w_i(\bar p)\f$.
///
/// Every implementation is a partition of unity, \f$\sum_i w_i = 1\f$ and
/// \f$\sum_i \nabla w_i = 0\f$, with analytic gradients. For sheets (coplanar frames) and rods
/// (collinear frames) the gradients lie in the plane or along the line; the missing directions of
/// \f$F\f$ come from the frame rotations.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// The shape functions a frame body can use (shape/shape_factory.hpp makes them): trilinear and
/// linear (Kuhn split) interpolate on a frame grid; Shepard, Wendland and moving least squares
/// work on any cloud of frames.
enum class ShapeFunctionKind { Trilinear, Linear, Shepard, Wendland, Mls };

/// The scene file's word for the kind ("trilinear", ..., "mls"), and back.
const char* to_string(ShapeFunctionKind kind);
std::optional<ShapeFunctionKind> shape_function_kind(std::string_view name);

/// True for the kinds that interpolate on a frame grid (trilinear, linear).
bool needs_frame_grid(ShapeFunctionKind kind);

/// One neighbour frame of a point: its index in the body's frame list, weight and gradient.
struct Neighbour {
  int frame = -1;
  double weight = 0.0;
  Vec3 gradient = Vec3::Zero();
};

/// Interface of a shape function over a fixed set of frames.
class ShapeFunction {
 public:
  virtual ~ShapeFunction() = default;
  /// Clears `out` and fills it with the neighbours of rest point `p` (weights that are exactly
  /// zero may be left out). Throws std::invalid_argument if `p` has no neighbour.
  virtual void evaluate(const Vec3& p, std::vector<Neighbour>& out) const = 0;
  /// Name as used in scene files: "trilinear", "linear", "shepard", "wendland", "mls".
  virtual std::string name() const = 0;
};

}  // namespace fascia
