/// @file
/// Tests of the VTK XML writers: structure, exact round trip of doubles, validation and the
/// atomic .pvd update. Files are read back with a tiny string-search reader.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fascia/io/vtk_writer.hpp"

namespace fascia {
namespace {

namespace fs = std::filesystem;

/// Reads a whole file into a string.
std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The opening tag `<DataArray ... Name="name" ...>` of a named array, or "" if absent.
std::string data_array_tag(const std::string& xml, const std::string& name) {
  const std::size_t name_pos = xml.find("Name=\"" + name + "\"");
  if (name_pos == std::string::npos) return {};
  const std::size_t begin = xml.rfind("<DataArray", name_pos);
  const std::size_t end = xml.find('>', name_pos);
  return xml.substr(begin, end - begin + 1);
}

/// The whitespace-separated tokens between a named array's opening and closing tags.
std::vector<std::string> data_array_tokens(const std::string& xml, const std::string& name) {
  const std::size_t name_pos = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(name_pos, std::string::npos) << "array " << name << " missing";
  if (name_pos == std::string::npos) return {};
  const std::size_t body = xml.find('>', name_pos) + 1;
  const std::size_t close = xml.find("</DataArray>", body);
  std::istringstream in(xml.substr(body, close - body));
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

/// A named array's values parsed as doubles (strtod is correctly rounded).
std::vector<double> data_array_doubles(const std::string& xml, const std::string& name) {
  std::vector<double> values;
  for (const auto& t : data_array_tokens(xml, name)) values.push_back(std::strtod(t.c_str(), nullptr));
  return values;
}

/// A named array's values parsed as integers.
std::vector<long long> data_array_ints(const std::string& xml, const std::string& name) {
  std::vector<long long> values;
  for (const auto& t : data_array_tokens(xml, name)) values.push_back(std::stoll(t));
  return values;
}

/// Number of non-overlapping occurrences of `needle` in `text`.
std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos;
       pos = text.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

/// Expects `fn` to throw std::runtime_error whose message contains every string of `parts`.
template <class Fn>
void expect_runtime_error(Fn&& fn, const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    for (const auto& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << msg;
  }
}

/// Values chosen to break any writer that does not print 17 significant digits.
const std::vector<double> kTricky = {0.1,
                                     1.0 / 3.0,
                                     -2.0 / 7.0,
                                     3.141592653589793,
                                     1e-300,
                                     -2.5e300,
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::max(),
                                     std::nextafter(1.0, 2.0),
                                     -0.0,
                                     123456789.123456789,
                                     0.0};

/// A unit quad (4 points, 1 cell) with a scalar, a vector and a tensor array.
VtuData quad_mesh() {
  VtuData data;
  data.points = {Vec3(0.1, 0.2, 0.3), Vec3(1.0 / 3.0, 0.0, -1e-17), Vec3(1.0, 1.0, 0.0),
                 Vec3(0.0, 1.0, 2.0 / 3.0)};
  data.cells = {{0, 1, 2, 3}};
  data.vtk_cell_type = 9;
  PointArray scalar{"pressure", 1, {kTricky[0], kTricky[1], kTricky[2], kTricky[3]}};
  PointArray vector{"velocity", 3, {}};
  for (int i = 0; i < 12; ++i) vector.values.push_back(kTricky[static_cast<std::size_t>(i)]);
  PointArray tensor{"stress", 9, {}};
  for (int i = 0; i < 36; ++i) {
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    tensor.values.push_back(sign * kTricky[static_cast<std::size_t>(i * 5) % kTricky.size()]);
  }
  data.point_data = {scalar, vector, tensor};
  return data;
}

/// Expects bitwise-identical doubles (so that -0.0 and 0.0 differ).
void expect_exact(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i], expected[i]) << "index " << i;
    EXPECT_EQ(std::signbit(actual[i]), std::signbit(expected[i])) << "index " << i;
  }
}

/// Gives each test its own empty temporary directory.
class VtkWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fascia_test_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(VtkWriterTest, WritesUnstructuredGridStructure) {
  const std::string path = file("quad.vtu");
  write_vtu(path, quad_mesh());
  const std::string xml = read_text(path);

  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>", 0), 0U);
  EXPECT_NE(xml.find("<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                     "byte_order=\"LittleEndian\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">"), std::string::npos);
  for (const std::string tag : {"VTKFile", "UnstructuredGrid", "Piece", "Points", "Cells",
                                "PointData"}) {
    EXPECT_EQ(count(xml, "<" + tag + ">") + count(xml, "<" + tag + " "), 1U) << tag;
    EXPECT_EQ(count(xml, "</" + tag + ">"), 1U) << tag;
    EXPECT_LT(xml.find("<" + tag), xml.find("</" + tag + ">")) << tag;
  }
  EXPECT_EQ(count(xml, "<DataArray"), count(xml, "</DataArray>"));
  EXPECT_EQ(count(xml, "<DataArray"), 7U);  // points, 3 cell arrays, 3 point arrays

  const std::string points = data_array_tag(xml, "Points");
  EXPECT_NE(points.find("type=\"Float64\""), std::string::npos);
  EXPECT_NE(points.find("NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(data_array_tag(xml, "connectivity").find("type=\"Int64\""), std::string::npos);
  EXPECT_NE(data_array_tag(xml, "offsets").find("type=\"Int64\""), std::string::npos);
  EXPECT_NE(data_array_tag(xml, "types").find("type=\"UInt8\""), std::string::npos);
  const std::vector<std::pair<std::string, int>> arrays = {
      {"pressure", 1}, {"velocity", 3}, {"stress", 9}};
  for (const auto& [name, components] : arrays) {
    const std::string tag = data_array_tag(xml, name);
    EXPECT_NE(tag.find("type=\"Float64\""), std::string::npos) << tag;
    EXPECT_NE(tag.find("NumberOfComponents=\"" + std::to_string(components) + "\""),
              std::string::npos)
        << tag;
    EXPECT_NE(tag.find("format=\"ascii\""), std::string::npos) << tag;
  }
  // Point data sits inside <PointData>, after the cells.
  EXPECT_LT(xml.find("</Cells>"), xml.find("<PointData>"));
  EXPECT_LT(xml.find("<PointData>"), xml.find("Name=\"pressure\""));
  EXPECT_LT(xml.find("Name=\"stress\""), xml.find("</PointData>"));
}

TEST_F(VtkWriterTest, RoundTripsValuesExactly) {
  const VtuData data = quad_mesh();
  const std::string path = file("quad.vtu");
  write_vtu(path, data);
  const std::string xml = read_text(path);

  std::vector<double> coords;
  for (const Vec3& p : data.points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  expect_exact(data_array_doubles(xml, "Points"), coords);
  for (const auto& array : data.point_data) {
    SCOPED_TRACE(array.name);
    expect_exact(data_array_doubles(xml, array.name), array.values);
  }
  EXPECT_EQ(data_array_ints(xml, "connectivity"), (std::vector<long long>{0, 1, 2, 3}));
  EXPECT_EQ(data_array_ints(xml, "offsets"), (std::vector<long long>{4}));
  EXPECT_EQ(data_array_ints(xml, "types"), (std::vector<long long>{9}));
}

TEST_F(VtkWriterTest, WritesTriangleOffsets) {
  VtuData data;
  data.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  data.cells = {{0, 1, 2}, {1, 3, 2}};
  data.vtk_cell_type = 5;
  const std::string path = file("tri.vtu");
  write_vtu(path, data);
  const std::string xml = read_text(path);
  EXPECT_EQ(data_array_ints(xml, "connectivity"), (std::vector<long long>{0, 1, 2, 1, 3, 2}));
  EXPECT_EQ(data_array_ints(xml, "offsets"), (std::vector<long long>{3, 6}));
  EXPECT_EQ(data_array_ints(xml, "types"), (std::vector<long long>{5, 5}));
  EXPECT_NE(xml.find("<PointData>"), std::string::npos);
}

TEST_F(VtkWriterTest, WritesPointCloudWithVertexCells) {
  VtuData data;
  data.points = {Vec3(0, 0, 0), Vec3(1, 2, 3), Vec3(-1, -2, -3)};
  data.cells = vertex_cells(3);
  data.vtk_cell_type = 1;
  data.point_data = {{"id", 1, {0.0, 1.0, 2.0}}};
  const std::string path = file("cloud.vtu");
  write_vtu(path, data);
  const std::string xml = read_text(path);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\" NumberOfCells=\"3\""), std::string::npos);
  EXPECT_EQ(data_array_ints(xml, "connectivity"), (std::vector<long long>{0, 1, 2}));
  EXPECT_EQ(data_array_ints(xml, "offsets"), (std::vector<long long>{1, 2, 3}));
  EXPECT_EQ(data_array_ints(xml, "types"), (std::vector<long long>{1, 1, 1}));
}

TEST_F(VtkWriterTest, WritesEmptyGrid) {
  const std::string path = file("empty.vtu");
  write_vtu(path, VtuData{});
  const std::string xml = read_text(path);
  EXPECT_NE(xml.find("NumberOfPoints=\"0\" NumberOfCells=\"0\""), std::string::npos);
  EXPECT_TRUE(data_array_tokens(xml, "Points").empty());
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
}

TEST_F(VtkWriterTest, EscapesArrayNames) {
  VtuData data;
  data.points = {Vec3(0, 0, 0)};
  data.cells = vertex_cells(1);
  data.point_data = {{"a<b>&\"c\"", 1, {1.0}}};
  const std::string path = file("escape.vtu");
  write_vtu(path, data);
  const std::string xml = read_text(path);
  EXPECT_NE(xml.find("Name=\"a&lt;b&gt;&amp;&quot;c&quot;\""), std::string::npos);
}

TEST_F(VtkWriterTest, WrongArraySizeThrows) {
  VtuData data = quad_mesh();
  data.point_data[1].values.pop_back();  // velocity: 11 values for 4 points x 3
  const std::string path = file("bad.vtu");
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "velocity", "11", "12"});
  EXPECT_FALSE(fs::exists(path));

  data = quad_mesh();
  data.point_data[2].components = 3;  // stress: 36 values but declared as 3 components
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "stress"});
  data = quad_mesh();
  data.point_data[0].components = 0;
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "pressure"});
  data = quad_mesh();
  data.point_data[0].name.clear();
  expect_runtime_error([&] { write_vtu(path, data); }, {path});
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(VtkWriterTest, NonFiniteValuesThrow) {
  const std::string path = file("nan.vtu");
  VtuData data = quad_mesh();
  data.point_data[2].values[17] = std::numeric_limits<double>::quiet_NaN();
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "stress"});
  EXPECT_FALSE(fs::exists(path));

  data = quad_mesh();
  data.point_data[0].values[3] = -std::numeric_limits<double>::infinity();
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "pressure"});

  data = quad_mesh();
  data.points[2].y() = std::numeric_limits<double>::quiet_NaN();
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "Points"});
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(VtkWriterTest, NonFiniteValueDoesNotClobberExistingFile) {
  const std::string path = file("keep.vtu");
  write_vtu(path, quad_mesh());
  const std::string before = read_text(path);
  VtuData data = quad_mesh();
  data.point_data[1].values[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_vtu(path, data), std::runtime_error);
  EXPECT_EQ(read_text(path), before);
}

TEST_F(VtkWriterTest, InvalidCellsThrow) {
  const std::string path = file("cells.vtu");
  VtuData data = quad_mesh();
  data.cells = {{0, 1, 2, 4}};
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "index 4"});
  data.cells = {{0, -1, 2, 3}};
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "index -1"});
  data.cells = {{0, 1, 2}};  // a quad with three nodes
  expect_runtime_error([&] { write_vtu(path, data); }, {path, "cell 0"});
  data.cells = {{0, 1, 2, 3}};
  data.vtk_cell_type = 0;
  expect_runtime_error([&] { write_vtu(path, data); }, {path});
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(VtkWriterTest, UnwritablePathThrowsWithPath) {
  const std::string vtu = file("no/such/dir/out.vtu");
  expect_runtime_error([&] { write_vtu(vtu, quad_mesh()); }, {vtu, "No such file or directory"});
  const std::string pvd = file("no/such/dir/out.pvd");
  expect_runtime_error([&] { write_pvd(pvd, {{0.0, 0, "a", "a.vtu"}}); }, {pvd});
  // A directory in place of the file.
  fs::create_directories(dir_ / "taken.vtu");
  expect_runtime_error([&] { write_vtu(file("taken.vtu"), quad_mesh()); }, {file("taken.vtu")});
}

TEST_F(VtkWriterTest, PvdListsEntriesAndLeavesNoTemporary) {
  const std::string path = file("run.pvd");
  std::vector<PvdEntry> entries = {{0.0, 0, "tissue", "run_0000.vtu"},
                                   {0.1, 0, "tissue", "run_0001.vtu"},
                                   {0.1, 1, "frames", "frames_0001.vtu"}};
  write_pvd(path, entries);
  std::string xml = read_text(path);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>", 0), 0U);
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\" version=\"0.1\""), std::string::npos);
  EXPECT_EQ(count(xml, "<Collection>"), 1U);
  EXPECT_EQ(count(xml, "</Collection>"), 1U);
  EXPECT_EQ(count(xml, "<DataSet "), 3U);
  EXPECT_NE(xml.find("<DataSet timestep=\"0\" part=\"0\" name=\"tissue\" file=\"run_0000.vtu\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("<DataSet timestep=\"0.1\" part=\"1\" name=\"frames\" "
                     "file=\"frames_0001.vtu\"/>"),
            std::string::npos);
  EXPECT_LT(xml.find("run_0000.vtu"), xml.find("run_0001.vtu"));
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  // Rewriting replaces the collection.
  entries.push_back({1.0 / 3.0, 0, "tissue", "run_0002.vtu"});
  write_pvd(path, entries);
  xml = read_text(path);
  EXPECT_EQ(count(xml, "<DataSet "), 4U);
  EXPECT_NE(xml.find("timestep=\"0.3333333333333333\""), std::string::npos);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "run.pvd");
  }
}

TEST_F(VtkWriterTest, PvdRejectsNonFiniteTime) {
  const std::string path = file("bad.pvd");
  expect_runtime_error(
      [&] { write_pvd(path, {{std::numeric_limits<double>::quiet_NaN(), 0, "a", "a.vtu"}}); },
      {path, "a.vtu"});
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(VtkWriterTest, EmptyPvdIsValid) {
  const std::string path = file("empty.pvd");
  write_pvd(path, {});
  const std::string xml = read_text(path);
  EXPECT_NE(xml.find("<Collection>"), std::string::npos);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
}

TEST(VertexCells, OneCellPerPoint) {
  EXPECT_TRUE(vertex_cells(0).empty());
  EXPECT_EQ(vertex_cells(3), (std::vector<std::vector<int>>{{0}, {1}, {2}}));
  EXPECT_THROW(vertex_cells(-1), std::invalid_argument);
}

TEST_F(VtkWriterTest, WritesMillionPointsQuickly) {
  constexpr int kPoints = 1'000'000;
  VtuData data;
  data.points.resize(kPoints);
  PointArray scalar{"s", 1, std::vector<double>(kPoints)};
  for (int i = 0; i < kPoints; ++i) {
    data.points[static_cast<std::size_t>(i)] = Vec3(i * 1e-3, std::sin(i), std::cos(i));
    scalar.values[static_cast<std::size_t>(i)] = 1.0 / (i + 1.0);
  }
  data.cells = vertex_cells(kPoints);
  data.point_data = {scalar};
  const std::string path = file("big.vtu");
  const auto start = std::chrono::steady_clock::now();
  write_vtu(path, data);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("write_seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 20.0);  // generous: sanitizer and debug builds included
  const std::string xml = read_text(path);
  const std::vector<double> s = data_array_doubles(xml, "s");
  ASSERT_EQ(s.size(), static_cast<std::size_t>(kPoints));
  EXPECT_EQ(s[kPoints - 1], scalar.values[kPoints - 1]);
  EXPECT_EQ(s[12345], scalar.values[12345]);
}

}  // namespace
}  // namespace fascia
