#pragma once
/// @file
/// `Overloaded{f, g, ...}`: one callable from several lambdas, for std::visit over a variant.

namespace fascia {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// Needed by clang before 17 (no C++20 aggregate deduction).
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace fascia
