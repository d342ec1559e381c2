#pragma once
/// @file
/// The error of every mesh reader (gmsh, STL/OBJ, VTK legacy, VTU).

#include <stdexcept>

namespace fascia {

/// Thrown for a missing, unreadable or malformed mesh file. The message starts with the file's
/// path, followed by ":line" where the parser knows the line: "liver.vtk:12: ...".
struct MeshFileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace fascia
