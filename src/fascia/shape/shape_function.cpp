#include "fascia/shape/shape_function.hpp"

#include <array>
#include <utility>

namespace fascia {

namespace {

constexpr std::array<std::pair<ShapeFunctionKind, const char*>, 5> kShapeFunctionNames = {{
    {ShapeFunctionKind::Trilinear, "trilinear"},
    {ShapeFunctionKind::Linear, "linear"},
    {ShapeFunctionKind::Shepard, "shepard"},
    {ShapeFunctionKind::Wendland, "wendland"},
    {ShapeFunctionKind::Mls, "mls"},
}};

}  // namespace

const char* to_string(ShapeFunctionKind kind) {
  for (const auto& [k, name] : kShapeFunctionNames)
    if (k == kind) return name;
  return "unknown";
}

std::optional<ShapeFunctionKind> shape_function_kind(std::string_view name) {
  for (const auto& [kind, word] : kShapeFunctionNames)
    if (name == word) return kind;
  return std::nullopt;
}

bool needs_frame_grid(ShapeFunctionKind kind) {
  return kind == ShapeFunctionKind::Trilinear || kind == ShapeFunctionKind::Linear;
}

}  // namespace fascia
