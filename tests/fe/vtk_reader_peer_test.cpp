// Independent reader for the FE pictures: VTK's own XML reader (the one
// ParaView uses; Debian python3-vtk9, through tests/tools/read_with_vtk.py)
// reads the files `simchair ring` and the rubber stage write, and what it
// sees is compared with the models that wrote them:
//
//  - ring_theta0.vtu / ring_mid.vtu: every node where the mesh has it, a line
//    cell per frame element, and at the loaded node the displacement under
//    the 1 N radial load equal to the first column of the compliance k1^-1
//    from guide_ring_k1.csv (the same solve, so to solver precision);
//  - a rubber indentation's .pvd: every increment's .vtu found and read,
//    quadratic triangles, deformed points minus displacement = the mesh.
//
// Any VTK error or warning while reading fails the test.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/spring_table.h"
#include "fe/guide_ring_stiffness.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

struct VtkArray {
  int components = 0;
  std::vector<double> values;
  Eigen::Vector3d Tuple3(int i) const { return {values[3 * i], values[3 * i + 1], values[3 * i + 2]}; }
};

// One data set as VTK read it (the blocks of read_with_vtk.py).
struct VtkDataset {
  std::string path;
  int points = -1, cells = -1;
  std::map<int, int> cell_types;  // VTK cell type -> count
  std::map<std::string, VtkArray> point_data, cell_data;
  std::vector<double> coordinates;  // x y z per point
};

std::vector<VtkDataset> ParseReaderOutput(const std::string& text) {
  std::vector<VtkDataset> sets;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "dataset") {
      VtkDataset d;
      std::string points_word, cells_word;
      in >> d.path >> points_word >> d.points >> cells_word >> d.cells;
      sets.push_back(d);
      continue;
    }
    if (sets.empty()) continue;
    VtkDataset& d = sets.back();
    if (word == "celltypes") {
      int type = 0, count = 0;
      while (in >> type >> count) d.cell_types[type] = count;
    } else if (word == "point" || word == "cell") {
      std::string name;
      VtkArray a;
      in >> name >> a.components;
      for (double v = 0; in >> v;) a.values.push_back(v);
      (word == "point" ? d.point_data : d.cell_data)[name] = a;
    } else if (word == "coordinates") {
      for (double v = 0; in >> v;) d.coordinates.push_back(v);
    }
  }
  return sets;
}

// Runs the reader on `file`; its exit status and what it printed.
std::vector<VtkDataset> ReadWithVtk(const fs::path& file, int* status, std::string* messages) {
  const fs::path out = file.string() + ".vtk.txt", err = file.string() + ".vtk.err";
  // /usr/bin/python3: Debian's python3-vtk9 is installed for the system
  // interpreter, not for one a user may have first on the PATH.
  const std::string command = "/usr/bin/python3 " + std::string(SIMCHAIR_SOURCE_DIR) +
                              "/tests/tools/read_with_vtk.py " + file.string() + " > " + out.string() + " 2> " +
                              err.string();
  *status = WEXITSTATUS(std::system(command.c_str()));
  std::ifstream o(out), e(err);
  std::stringstream text, error;
  text << o.rdbuf();
  error << e.rdbuf();
  *messages = error.str();
  return ParseReaderOutput(text.str());
}

fs::path FreshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_vtk_peer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

constexpr int kVtkLine = 3, kVtkQuadraticTriangle = 22;

TEST(VtkReaderPeer, ReadsTheDeformedRingsWithTheCompliance) {
  const Installation inst = LoadInstallation(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
  const fs::path dir = FreshDirectory("ring");
  RunRingStage(inst, dir, Log(Log::Level::kQuiet), RingStageOptions{.plot = false});
  const GuideRingStiffness k = ComputeGuideRingStiffness(inst.guide_ring.steel);
  const SpringTable table = ReadSpringTable(dir / "guide_ring_k1.csv", TableReadOptions{});
  const int nodes = k.mesh.node_count();
  const int elements = static_cast<int>(k.mesh.elements.size());

  struct Case {
    const char* file;
    Eigen::Index row;  // of the k1 table: the load point
  };
  for (const Case& c : {Case{"ring_theta0.vtu", 0}, Case{"ring_mid.vtu", table.values.rows() - 1}}) {
    SCOPED_TRACE(c.file);
    int status = -1;
    std::string messages;
    const std::vector<VtkDataset> sets = ReadWithVtk(dir / c.file, &status, &messages);
    ASSERT_EQ(status, 0) << messages;
    ASSERT_EQ(sets.size(), 1u);
    const VtkDataset& d = sets[0];
    EXPECT_EQ(d.points, nodes);
    EXPECT_EQ(d.cells, elements);
    EXPECT_EQ(d.cell_types, (std::map<int, int>{{kVtkLine, elements}}));
    ASSERT_EQ(d.coordinates.size(), 3u * nodes);
    for (int i = 0; i < nodes; ++i) {
      const Eigen::Vector3d x(d.coordinates[3 * i], d.coordinates[3 * i + 1], d.coordinates[3 * i + 2]);
      EXPECT_EQ(x, k.mesh.p_R_nodes.row(i).transpose()) << "node " << i;  // shortest round trip: exact
    }
    ASSERT_EQ(d.point_data.count("displacement_m"), 1u);
    ASSERT_EQ(d.point_data.count("load_N"), 1u);
    const VtkArray& u = d.point_data.at("displacement_m");
    const VtkArray& f = d.point_data.at("load_N");
    ASSERT_EQ(u.components, 3);
    ASSERT_EQ(u.values.size(), 3u * nodes);
    ASSERT_EQ(f.values.size(), 3u * nodes);
    // The one loaded node carries 1 N radially outward at the load point's theta.
    int loaded = -1;
    for (int i = 0; i < nodes; ++i) {
      if (f.Tuple3(i).norm() == 0.0) continue;
      EXPECT_EQ(loaded, -1) << "a second loaded node " << i;
      loaded = i;
    }
    ASSERT_GE(loaded, 0);
    const double theta = table.values(c.row, 0) * std::numbers::pi / 180.0;
    const Eigen::Vector3d e_r = RingRadialUnit(theta);
    EXPECT_NEAR((f.Tuple3(loaded) - e_r).norm(), 0.0, 1e-15);
    EXPECT_NEAR(std::atan2(d.coordinates[3 * loaded + 1], d.coordinates[3 * loaded]), theta, 1e-12);
    // (u_r, u_z) there = first column of the (r, z) compliance, k1^-1. Both
    // come from one factorisation and the files keep 17 digits: they agree
    // to ~1e-15 (printed); 1e-10 leaves room for the rounding of the 2x2
    // inversion and of a different BLAS, nothing for a wrong node or sign.
    Eigen::Matrix2d k1;
    k1 << table.values(c.row, 1), table.values(c.row, 2), table.values(c.row, 3), table.values(c.row, 4);
    const Eigen::Vector2d compliance = k1.inverse().col(0);
    const Eigen::Vector3d u_load = u.Tuple3(loaded);
    std::printf("%s: u_r %.17g m (C_rr %.17g), u_z %.17g m (C_zr %.17g)\n", c.file, u_load.dot(e_r), compliance(0),
                u_load.z(), compliance(1));
    EXPECT_NEAR(u_load.dot(e_r), compliance(0), 1e-10 * compliance(0));
    EXPECT_NEAR(u_load.z(), compliance(1), 1e-10 * compliance(0));
    for (double v : u.values) ASSERT_TRUE(std::isfinite(v));
  }
  fs::remove_all(dir);
}

TEST(VtkReaderPeer, ReadsEveryIncrementOfARubberCollection) {
  HoldDownRingParameters hd = testing::CoarseReferenceInsert();
  constexpr int kIncrements = 3;
  hd.model.depth_increments = kIncrements;
  const IndentationSetup setup = HoldDownInsertSetup(hd);
  const fs::path dir = FreshDirectory("rubber");
  PlanarRubberContactModel model = PlanarIndentationModel(setup, Log(Log::Level::kQuiet));
  RunIndentationWritingVtk(setup, model, kIncrements, Log(Log::Level::kQuiet), dir);

  int status = -1;
  std::string messages;
  const std::vector<VtkDataset> sets = ReadWithVtk(dir / (setup.name + ".pvd"), &status, &messages);
  ASSERT_EQ(status, 0) << messages;
  ASSERT_EQ(sets.size(), static_cast<size_t>(kIncrements + 1));  // the start and every increment
  const auto& mesh = setup.problem.mesh;
  const int nodes = static_cast<int>(mesh.nodes_m.size());
  const int triangles = static_cast<int>(mesh.triangles.size());
  double max_displacement = 0.0;
  for (const VtkDataset& d : sets) {
    SCOPED_TRACE(d.path);
    EXPECT_EQ(d.points, nodes);
    EXPECT_EQ(d.cells, triangles);
    EXPECT_EQ(d.cell_types, (std::map<int, int>{{kVtkQuadraticTriangle, triangles}}));
    ASSERT_EQ(d.point_data.count("displacement_m"), 1u);
    ASSERT_EQ(d.cell_data.count("von_Mises_Pa"), 1u);
    ASSERT_EQ(d.cell_data.count("pressure_Pa"), 1u);
    const VtkArray& u = d.point_data.at("displacement_m");
    ASSERT_EQ(u.values.size(), 3u * nodes);
    ASSERT_EQ(d.coordinates.size(), 3u * nodes);
    // Points are the deformed positions x + u (Float64), u is written in
    // single precision (Float32): x = point - u to u's rounding, 2^-24 |u|,
    // plus 1e-15 m for the double sum.
    for (int i = 0; i < nodes; ++i) {
      const Eigen::Vector3d point(d.coordinates[3 * i], d.coordinates[3 * i + 1], d.coordinates[3 * i + 2]);
      const Eigen::Vector3d x = point - u.Tuple3(i);
      const double rounding = 1e-15 + 0x1p-24 * u.Tuple3(i).cwiseAbs().maxCoeff();
      EXPECT_NEAR(x.x(), mesh.nodes_m[static_cast<size_t>(i)].x(), rounding) << "node " << i;
      EXPECT_NEAR(x.y(), mesh.nodes_m[static_cast<size_t>(i)].y(), rounding) << "node " << i;
      EXPECT_EQ(x.z(), 0.0);
      max_displacement = std::max(max_displacement, u.Tuple3(i).norm());
    }
    for (const auto& [name, a] : d.cell_data) {
      ASSERT_EQ(a.values.size(), static_cast<size_t>(triangles)) << name;
      for (double v : a.values) ASSERT_TRUE(std::isfinite(v)) << name;
    }
  }
  // The first data set is the undeformed start; the rubber moved by the end.
  for (double v : sets.front().point_data.at("displacement_m").values) EXPECT_EQ(v, 0.0);
  EXPECT_GT(max_displacement, 0.5 * setup.max_depth_m);
  fs::remove_all(dir);
}

TEST(VtkReaderPeer, TheReaderRejectsATruncatedFile) {
  // The check itself can fail: a file whose point array is short.
  const fs::path dir = FreshDirectory("bad");
  {
    std::ofstream out(dir / "short.vtu");
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\"><UnstructuredGrid>"
           "<Piece NumberOfPoints=\"3\" NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" "
           "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0</DataArray></Points><Cells>"
           "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray>"
           "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray>"
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">5</DataArray></Cells></Piece>"
           "</UnstructuredGrid></VTKFile>\n";
  }
  int status = -1;
  std::string messages;
  ReadWithVtk(dir / "short.vtu", &status, &messages);
  EXPECT_EQ(status, 1);
  EXPECT_NE(messages.find("too short"), std::string::npos) << messages;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair
