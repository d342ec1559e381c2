#include "fascia/shape/shape_function.hpp"

#include "fascia/math/enum_names.hpp"

namespace fascia {

namespace {

constexpr EnumNames<ShapeFunctionKind, 5> kShapeFunctionNames = {{
    {ShapeFunctionKind::Trilinear, "trilinear"},
    {ShapeFunctionKind::Linear, "linear"},
    {ShapeFunctionKind::Shepard, "shepard"},
    {ShapeFunctionKind::Wendland, "wendland"},
    {ShapeFunctionKind::Mls, "mls"},
}};

}  // namespace

const char* to_string(ShapeFunctionKind kind) { return name_in(kShapeFunctionNames, kind); }

std::optional<ShapeFunctionKind> shape_function_kind(std::string_view name) {
  return value_in(kShapeFunctionNames, name);
}

bool needs_frame_grid(ShapeFunctionKind kind) {
  return kind == ShapeFunctionKind::Trilinear || kind == ShapeFunctionKind::Linear;
}

}  // namespace fascia
