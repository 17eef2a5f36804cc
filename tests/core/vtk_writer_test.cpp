// WriteVtu (core/vtk_writer.h): the .vtu holds every point, cell, offset,
// type and field value as written (numbers read back to the same double), in
// ASCII and in the default zlib-compressed appended binary (decoded here with
// zlib's inflate along VTK's block layout; VTK's own reader reads the real
// outputs in tests/fe/vtk_reader_peer_test.cpp), parses as XML with the
// element structure ParaView's reader expects, and a field of the wrong
// length is an error that leaves no file.
#include "core/vtk_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace simchair::vtk_writer_test {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The whitespace-separated numbers of the DataArray that `marker` names
// (Name="...") or of the first one after it (an element such as <Points>).
std::vector<double> ArrayAfter(const std::string& text, const std::string& marker) {
  auto at = text.find(marker);
  if (marker.rfind("Name=", 0) != 0) at = text.find("<DataArray", at);
  const auto start = text.find('>', at) + 1;
  const auto end = text.find("</DataArray>", start);
  std::istringstream in(text.substr(start, end - start));
  std::vector<double> values;
  double v = 0;
  while (in >> v) values.push_back(v);
  return values;
}

// The appended, zlib-compressed array that `marker` names (or the first one
// after it), decoded into values of type T: UInt64 header (blocks, block
// size, last partial size, compressed sizes), then the blocks.
template <typename T>
std::vector<T> AppendedArrayAfter(const std::string& text, const std::string& marker) {
  auto at = text.find(marker);
  if (marker.rfind("Name=", 0) != 0) at = text.find("<DataArray", at);
  const auto offset_at = text.find("offset=\"", at) + 8;
  const std::size_t offset = std::stoul(text.substr(offset_at, text.find('"', offset_at) - offset_at));
  const std::size_t data = text.find('_', text.find("<AppendedData encoding=\"raw\">")) + 1 + offset;
  auto word = [&](std::size_t i) {
    std::uint64_t v;
    std::memcpy(&v, text.data() + data + 8 * i, 8);
    return v;
  };
  const std::uint64_t blocks = word(0), block_size = word(1), last = word(2);
  std::string bytes;
  std::size_t at_block = data + 8 * (3 + blocks);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    uLongf size = (b + 1 == blocks && last != 0) ? last : block_size;
    std::string out(size, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &size,
                         reinterpret_cast<const Bytef*>(text.data() + at_block), word(3 + b)),
              Z_OK);
    bytes += out.substr(0, size);
    at_block += word(3 + b);
  }
  EXPECT_EQ(bytes.size() % sizeof(T), 0u);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

VtkUnstructuredGrid TwoTriangles() {
  VtkUnstructuredGrid grid;
  grid.points.resize(4, 3);
  grid.points << 0.0, 0.0, 0.0, 1.0 / 3.0, 0.0, 0.0, 1.0 / 3.0, 2.0e-7, 0.0, -0.1, 1e5 + 0.125, 0.0;
  grid.cells = {{0, 1, 2}, {0, 2, 3}};
  grid.cell_types = {VtkCellType::kTriangle, VtkCellType::kTriangle};
  VtkField u{"displacement_m", Eigen::MatrixXd(4, 3)};
  u.values << 1e-300, -2.5, 3.0, 0.1, 0.2, 0.3, 4.0, 5.0, 6.0, -7.0, 8.0, 1.0 / 7.0;
  grid.point_data.push_back(u);
  VtkField s{"von_Mises_Pa", Eigen::MatrixXd(2, 1)};
  s.values << 1.234567890123e6, 0.0;
  grid.cell_data.push_back(s);
  return grid;
}

TEST(VtkWriter, EveryValueReadsBackExactly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "vtk_writer_exact";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const VtkUnstructuredGrid grid = TwoTriangles();
  WriteVtu(dir / "g.vtu", grid, VtkEncoding::kAscii);
  const std::string text = ReadAll(dir / "g.vtu");
  EXPECT_NE(text.find("<Piece NumberOfPoints=\"4\" NumberOfCells=\"2\">"), std::string::npos);

  const std::vector<double> points = ArrayAfter(text, "<Points>");
  ASSERT_EQ(points.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(points[static_cast<size_t>(i)], grid.points(i / 3, i % 3)) << i;
  const std::vector<double> u = ArrayAfter(text, "Name=\"displacement_m\"");
  ASSERT_EQ(u.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(u[static_cast<size_t>(i)], grid.point_data[0].values(i / 3, i % 3)) << i;
  EXPECT_NE(text.find("Name=\"displacement_m\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_EQ(ArrayAfter(text, "Name=\"von_Mises_Pa\""), (std::vector<double>{1.234567890123e6, 0.0}));
  EXPECT_EQ(ArrayAfter(text, "Name=\"connectivity\""), (std::vector<double>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(ArrayAfter(text, "Name=\"offsets\""), (std::vector<double>{3, 6}));
  EXPECT_EQ(ArrayAfter(text, "Name=\"types\""), (std::vector<double>{5, 5}));
  // Balanced elements in the order of the VTK XML format.
  for (const char* tag : {"VTKFile", "UnstructuredGrid", "Piece", "PointData", "CellData", "Points", "Cells"}) {
    EXPECT_NE(text.find(std::string("<") + tag), std::string::npos) << tag;
    EXPECT_NE(text.find(std::string("</") + tag + ">"), std::string::npos) << tag;
  }
  EXPECT_LT(text.find("<PointData>"), text.find("<CellData>"));
  EXPECT_LT(text.find("<CellData>"), text.find("<Points>"));
  EXPECT_LT(text.find("<Points>"), text.find("<Cells>"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);  // no temporary left
}

TEST(VtkWriter, TheCompressedBinaryHoldsEveryValueBitForBit) {
  const fs::path dir = fs::path(::testing::TempDir()) / "vtk_writer_zlib";
  fs::remove_all(dir);
  fs::create_directories(dir);
  VtkUnstructuredGrid grid = TwoTriangles();
  // More than one 32 KiB block for the points (5000 x 3 doubles = 120 kB).
  const Eigen::Index n = 5000;
  grid.points.conservativeResize(n, 3);
  for (Eigen::Index i = 4; i < n; ++i) grid.points.row(i) << std::sin(0.1 * i), 1.0 / (i + 1.0), 0.0;
  grid.point_data[0].values.conservativeResize(n, 3);
  for (Eigen::Index i = 4; i < n; ++i) grid.point_data[0].values.row(i) << 1e-3 * i, -2e-3 * i, 0.0;
  WriteVtu(dir / "g.vtu", grid);
  const std::string text = ReadAll(dir / "g.vtu");
  EXPECT_NE(text.find("header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const std::vector<double> points = AppendedArrayAfter<double>(text, "<Points>");
  ASSERT_EQ(points.size(), static_cast<size_t>(3 * n));
  for (Eigen::Index i = 0; i < 3 * n; ++i) ASSERT_EQ(points[static_cast<size_t>(i)], grid.points(i / 3, i % 3)) << i;
  const std::vector<double> u = AppendedArrayAfter<double>(text, "Name=\"displacement_m\"");
  ASSERT_EQ(u.size(), static_cast<size_t>(3 * n));
  for (Eigen::Index i = 0; i < 3 * n; ++i)
    ASSERT_EQ(u[static_cast<size_t>(i)], grid.point_data[0].values(i / 3, i % 3)) << i;
  EXPECT_EQ(AppendedArrayAfter<double>(text, "Name=\"von_Mises_Pa\""), (std::vector<double>{1.234567890123e6, 0.0}));
  EXPECT_EQ(AppendedArrayAfter<std::int32_t>(text, "Name=\"connectivity\""), (std::vector<std::int32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(AppendedArrayAfter<std::int32_t>(text, "Name=\"offsets\""), (std::vector<std::int32_t>{3, 6}));
  EXPECT_EQ(AppendedArrayAfter<std::uint8_t>(text, "Name=\"types\""), (std::vector<std::uint8_t>{5, 5}));
  // A field asked for in single precision: Float32, each value the float
  // nearest to the double.
  grid.cell_data[0].precision = VtkPrecision::kFloat32;
  WriteVtu(dir / "f.vtu", grid);
  const std::string single = ReadAll(dir / "f.vtu");
  EXPECT_NE(single.find("type=\"Float32\" Name=\"von_Mises_Pa\""), std::string::npos);
  EXPECT_EQ(AppendedArrayAfter<float>(single, "Name=\"von_Mises_Pa\""), (std::vector<float>{1.234567890123e6f, 0.0f}));
  grid.cell_data[0].precision = VtkPrecision::kFloat64;
  // A third of the ASCII file or less.
  WriteVtu(dir / "a.vtu", grid, VtkEncoding::kAscii);
  EXPECT_LT(3 * fs::file_size(dir / "g.vtu"), fs::file_size(dir / "a.vtu"));
}

TEST(VtkWriter, AFieldOfTheWrongLengthIsAnErrorAndWritesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "vtk_writer_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  VtkUnstructuredGrid grid = TwoTriangles();
  grid.cell_data[0].values.resize(3, 1);
  grid.cell_data[0].values.setZero();
  try {
    WriteVtu(dir / "g.vtu", grid);
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("von_Mises_Pa"), std::string::npos) << e.what();
  }
  grid = TwoTriangles();
  grid.cell_types.pop_back();
  EXPECT_THROW(WriteVtu(dir / "g.vtu", grid), std::logic_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace simchair::vtk_writer_test
