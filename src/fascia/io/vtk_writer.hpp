#pragma once
/// @file
/// ParaView output: VTK XML unstructured grids (.vtu) and a .pvd collection of time steps.
/// The writers know nothing of the mechanics: they take plain arrays.

#include <string>
#include <vector>

#include "fascia/math/types.hpp"

namespace fascia {

/// A named point-data array: `components` values per point (1 scalar, 3 vector, 9 tensor
/// written row-major), `values.size() == components * point_count`.
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// An unstructured grid: points, cells of one VTK type (1 = vertex, 3 = line, 5 = triangle,
/// 9 = quad), and point data. A point cloud has one vertex cell per point.
struct VtuData {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> cells;
  int vtk_cell_type = 1;
  std::vector<PointArray> point_data;
};

/// Writes `data` as an ASCII VTK XML UnstructuredGrid. Throws std::runtime_error naming the
/// path if the file cannot be written, or if an array does not match the point count.
void write_vtu(const std::string& path, const VtuData& data);

/// One entry of a .pvd collection.
struct PvdEntry {
  double time = 0.0;
  int part = 0;
  std::string name;  ///< block name shown in ParaView
  std::string file;  ///< path relative to the .pvd
};

/// Writes (replaces) a .pvd collection listing `entries`; written atomically (temporary file then
/// rename) so that a run stopped at any moment leaves a valid collection.
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

/// VTK cells of a point cloud: one vertex cell per point.
std::vector<std::vector<int>> vertex_cells(int point_count);

}  // namespace fascia
