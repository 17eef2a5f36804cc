// ReadVtu / ReadPvd (core/vtk_reader.h): what WriteVtu and WritePvd write
// reads back -- points bit for bit, Float64 fields exactly, Float32 fields to
// the float nearest, cells and their types -- in the compressed binary (more
// than one zlib block) and in ASCII; a damaged file is an InputError naming it.
#include "core/vtk_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace simchair::vtk_reader_test {
namespace {

namespace fs = std::filesystem;

VtkUnstructuredGrid Wedges(Eigen::Index n_points) {
  VtkUnstructuredGrid grid;
  grid.points.resize(n_points, 3);
  for (Eigen::Index i = 0; i < n_points; ++i) grid.points.row(i) << std::sin(0.1 * i), 1.0 / (i + 1.0), 1e-7 * i;
  for (int c = 0; c + 15 <= n_points && c < 40; c += 15) {
    std::vector<int> cell;
    for (int k = 0; k < 15; ++k) cell.push_back(c + k);
    grid.cells.push_back(cell);
    grid.cell_types.push_back(VtkCellType::kQuadraticWedge);
  }
  VtkField u{"displacement_m", Eigen::MatrixXd(n_points, 3)};
  for (Eigen::Index i = 0; i < n_points; ++i) u.values.row(i) << 1e-3 * i, -1.0 / 3.0, 0.0;
  grid.point_data.push_back(u);
  VtkField s{"von_Mises_Pa", Eigen::MatrixXd(static_cast<Eigen::Index>(grid.cells.size()), 1),
             VtkPrecision::kFloat32};
  for (Eigen::Index c = 0; c < s.values.rows(); ++c) s.values(c) = 1.234567890123e6 * (c + 1);
  grid.cell_data.push_back(s);
  return grid;
}

void ExpectSame(const VtkUnstructuredGrid& a, const VtkUnstructuredGrid& b) {
  ASSERT_EQ(a.points.rows(), b.points.rows());
  EXPECT_EQ(a.points, b.points);   // bit for bit (Float64, or the shortest round-trip text)
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.cell_types, b.cell_types);
  ASSERT_EQ(b.point_data.size(), 1u);
  EXPECT_EQ(b.point_data[0].name, "displacement_m");
  EXPECT_EQ(b.point_data[0].values, a.point_data[0].values);
  ASSERT_EQ(b.cell_data.size(), 1u);
  EXPECT_EQ(b.cell_data[0].name, "von_Mises_Pa");
  for (Eigen::Index c = 0; c < a.cell_data[0].values.rows(); ++c)
    EXPECT_EQ(b.cell_data[0].values(c), static_cast<double>(static_cast<float>(a.cell_data[0].values(c))));
}

TEST(VtkReader, ReadsBackWhatTheWriterWrote) {
  const fs::path dir = fs::path(::testing::TempDir()) / "vtk_reader";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const VtkUnstructuredGrid grid = Wedges(4000);   // 96 kB of points: three zlib blocks
  WriteVtu(dir / "b.vtu", grid);
  ExpectSame(grid, ReadVtu(dir / "b.vtu"));
  // ASCII writes Float32 fields as the double's text: read back as written.
  WriteVtu(dir / "a.vtu", grid, VtkEncoding::kAscii);
  const VtkUnstructuredGrid ascii = ReadVtu(dir / "a.vtu");
  EXPECT_EQ(ascii.points, grid.points);
  EXPECT_EQ(ascii.cells, grid.cells);
  EXPECT_EQ(ascii.cell_data[0].values, grid.cell_data[0].values);
  WritePvd(dir / "s.pvd", {{0.0, "b.vtu"}, {0.00125, "a.vtu"}});
  const std::vector<PvdEntry> entries = ReadPvd(dir / "s.pvd");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].time, 0.00125);
  EXPECT_EQ(entries[1].vtu_file, fs::path("a.vtu"));
}

TEST(VtkReader, ADamagedFileIsAnInputErrorNamingIt) {
  const fs::path dir = fs::path(::testing::TempDir()) / "vtk_reader_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteVtu(dir / "g.vtu", Wedges(60));
  std::string text;
  {
    std::ifstream in(dir / "g.vtu", std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  {
    std::ofstream cut(dir / "cut.vtu", std::ios::binary);
    cut << text.substr(0, text.size() - 200);   // the appended data cut short
  }
  try {
    ReadVtu(dir / "cut.vtu");
    FAIL() << "no error for a truncated file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.vtu"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadVtu(dir / "missing.vtu"), InputError);
  {
    std::string bad = text;
    const std::size_t at = bad.find("offset=\"0\"");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, 10, "offset=\"zz\"");
    std::ofstream out(dir / "offset.vtu", std::ios::binary);
    out << bad;
  }
  EXPECT_THROW(ReadVtu(dir / "offset.vtu"), InputError);   // not a std::invalid_argument from stoull
  {
    std::ofstream pvd(dir / "bad.pvd");
    pvd << "<VTKFile><Collection><DataSet timestep=\"x\" file=\"g.vtu\"/></Collection></VTKFile>\n";
  }
  EXPECT_THROW(ReadPvd(dir / "bad.pvd"), InputError);
}

}  // namespace
}  // namespace simchair::vtk_reader_test
