#pragma once
/// @file
/// What the scene tests share: a small valid scene that the error tests change one thing in,
/// and the replacement that makes the change.

#include <gtest/gtest.h>

#include <string>

namespace fascia::test {

/// A small valid scene. Lines: 1 bodies, 2 name, 3 geometry, 4 frames, 5 material, 6 mass.
inline const std::string kSmallScene = R"(bodies:
  - name: cube
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    frames: {grid: [2, 2, 2]}
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    mass: 1
)";

/// `text` with its only occurrence of `from` replaced by `to`.
inline std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from << " occurs twice";
  std::string out = text;
  if (at != std::string::npos) out.replace(at, from.size(), to);
  return out;
}

}  // namespace fascia::test
