#include "core/units.h"
#include "stages/ring_stage.h"

#include <optional>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/gnuplot.h"
#include "core/vtk_writer.h"
#include "stages/stage_inputs.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

// `which` = 0: load at the first load point (a foot), 1: at the last (mid-segment).
VtkUnstructuredGrid DeformedRing(const GuideRingStiffness& k, int which) {
  const int load_point = which == 0 ? 0 : static_cast<int>(k.points.size()) - 1;
  VtkUnstructuredGrid grid;
  grid.points = k.mesh.p_R_nodes;
  const Eigen::Index n = k.mesh.node_count();
  VtkField displacement{"displacement_m", Eigen::MatrixXd(n, 3)};
  VtkField rotation{"rotation_rad", Eigen::MatrixXd(n, 3)};
  VtkField loaded{"load_N", Eigen::MatrixXd::Zero(n, 3)};
  const Eigen::VectorXd u = k.unit_radial_load_displacements.col(which);
  for (Eigen::Index i = 0; i < n; ++i) {
    displacement.values.row(i) = u.segment<3>(kFrameDofsPerNode * i).transpose();
    rotation.values.row(i) = u.segment<3>(kFrameDofsPerNode * i + 3).transpose();
  }
  const double theta = k.mesh.load_theta_rad[static_cast<size_t>(load_point)];
  loaded.values.row(k.mesh.load_nodes[static_cast<size_t>(load_point)]) = RingRadialUnit(theta).transpose();
  grid.point_data = {displacement, rotation, loaded};
  VtkField member{"member_ring0_foot1", Eigen::MatrixXd(static_cast<Eigen::Index>(k.mesh.elements.size()), 1)};
  for (size_t e = 0; e < k.mesh.elements.size(); ++e) {
    grid.cells.push_back({k.mesh.elements[e].node_1, k.mesh.elements[e].node_2});
    grid.cell_types.push_back(VtkCellType::kLine);
    member.values(static_cast<Eigen::Index>(e), 0) = static_cast<double>(k.mesh.elements[e].member);
  }
  grid.cell_data = {member};
  return grid;
}

std::string PlotScript(const SpringTable& table, int feet) {
  std::ostringstream s;
  s << GnuplotDataBlock("k1", table.values)
    << "set title 'Guide ring steel stiffness k1 between two feet (paper Fig. 12)'\n"
    << "set xlabel 'theta from a foot (deg); " << 180.0 / feet << " deg = mid-segment'\n"
    << "set ylabel 'stiffness (MN/m)'\n"
    << "set logscale y\nset grid\nset key top right\n"
    << "set y2label 'k_{rz} = k_{zr} (MN/m)'\nset y2tics\nset ytics nomirror\n"
    << "set xrange [0:" << 180.0 / feet << "]\n"
    << "plot $k1 using 1:($2/1e6) with lines lw 2 title 'k_{rr} (radial)', "
    << "$k1 using 1:($5/1e6) with lines lw 2 title 'k_{zz} (vertical)', "
    << "$k1 using 1:($3/1e6) axes x1y2 with lines lw 2 dt 2 title 'k_{rz} = k_{zr} (right axis)'\n";
  return s.str();
}

}  // namespace

const StageDescriptor& RingStage() {
  static const StageDescriptor stage =
      WithTasks(WithInputs<RingStageInputs>({"ring", "beam-3d-1", {"guide_ring.steel"}, {}, {}, {&GuideRingK1Contract()}}), &RingStageTasks);
  return stage;
}

std::string RingStageInputHash(const RingStageInputs& inputs) {
  return InputHashOf(RingStage(), {}, CanonicalText(inputs), {});
}

std::string RingStageInputHash(const Installation& installation) {
  return RingStageInputHash(RingStageInputs::From(installation));
}

SpringTable GuideRingK1Table(const GuideRingStiffness& k, const std::string& input_hash) {
  const bool clamped = k.structure.restrained.empty() || k.mesh.support_nodes.empty() ||
                       k.structure.restrained[static_cast<size_t>(kFrameDofsPerNode * k.mesh.support_nodes[0] + 3)];
  const Eigen::Index rows = static_cast<Eigen::Index>(k.points.size());
  Eigen::VectorXd theta(rows);
  Eigen::MatrixXd k2(rows, 4), k3(rows, 9);  // row-major 2x2 (rr rz zr zz), 3x3 (rr rz rt zr ... tt)
  for (Eigen::Index i = 0; i < rows; ++i) {
    const GuideRingStiffnessPoint& p = k.points[static_cast<size_t>(i)];
    // theta in degrees from the load point's index where the load points are
    // evenly spaced over the half segment, so that the last row reads 180/feet
    // exactly (from radians 16 feet gave 11.249999999999998 and combine's
    // range check failed at mid-segment).
    const double theta_deg = p.theta_rad / kDegree;
    const double feet = static_cast<double>(k.mesh.support_nodes.size());
    const double even_deg =
        feet > 0 && rows > 1 ? 180.0 / feet * static_cast<double>(i) / static_cast<double>(rows - 1) : theta_deg;
    theta(i) = std::abs(even_deg - theta_deg) < 1e-9 ? even_deg : theta_deg;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) k2(i, 2 * a + b) = p.k1_N_per_m(a, b);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) k3(i, 3 * a + b) = p.k1_rzt_N_per_m(a, b);
  }
  std::vector<std::pair<std::string, Eigen::VectorXd>> named = {{"theta_deg", theta}};
  const char* rz[] = {"rr", "rz", "zr", "zz"};
  for (int c = 0; c < 4; ++c) named.emplace_back(std::string("k_") + rz[c] + "_N_per_m", k2.col(c));
  const char* rzt = "rzt";
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      named.emplace_back(std::string("k3_") + rzt[a] + rzt[b] + "_N_per_m", k3.col(3 * a + b));
  SpringTable table = GuideRingK1Contract().TableOf(named);
  if (!table.values.allFinite()) throw SolverError("simchair ring: k1 is not finite");
  table.metadata = NewTableMetadata("simchair ring", input_hash);
  auto& m = table.metadata.entries;
  m.emplace_back("quantity", "guide ring steel stiffness k1 at the ring's centre line (paper Figs. 11-12)");
  m.emplace_back("axes", "r radial outward (away from the wheel axis), z vertical up, t tangential towards increasing theta");
  m.emplace_back("theta", "from a foot (0) to mid-segment (180/feet deg)");
  m.emplace_back("k_2x2", "inverse of the (r,z) compliance with every other DOF free");
  m.emplace_back("k3_3x3", "inverse of the (r,z,t) compliance");
  m.emplace_back("model", "Timoshenko frame: ring of " + std::to_string(k.mesh.ring_elements_per_segment) +
                              " elements per segment on " + std::to_string(k.mesh.support_nodes.size()) +
                              " feet (docs/ring-model.md)");
  m.emplace_back("foot_support", clamped ? "clamped at the feet's upper ends" : "pinned at the feet's upper ends");
  return table;
}

void RunRingStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log) {
  RunRingStage(installation, out_dir, log, RingStageOptions{});
}

void RunRingStage(const Installation& installation, const std::filesystem::path& out_dir, const Log& log,
                  const RingStageOptions& options) {
  RunRingStage(RingStageInputs::From(installation), out_dir, log, options);
}

void RunRingStage(const RingStageInputs& installation, const std::filesystem::path& out_dir, const Log& log,
                  const RingStageOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // gnuplot's start (it loads ~100 shared libraries) costs as much as the
  // whole ring; started first, it overlaps the solution.
  std::optional<GnuplotSession> own_plotter;
  if (options.plot && options.plotter == nullptr) own_plotter.emplace(log);
  const GuideRingSteelParameters& steel = installation.guide_ring.steel;
  GuideRingStiffness k;
  try {
    k = ComputeGuideRingStiffness(steel);
  } catch (const InputError& e) {
    if (installation.source.empty()) throw;
    throw InputError(installation.source.string() + ": " + e.what());
  }
  const SpringTable table = GuideRingK1Table(k, RingStageInputHash(installation));
  // Everything computed before anything is written.
  const VtkUnstructuredGrid at_foot = DeformedRing(k, 0);
  const VtkUnstructuredGrid at_mid = DeformedRing(k, 1);

  GuideRingK1Contract().CheckWritten(table);
  WriteSpringTable(out_dir / GuideRingK1Contract().file, table);
  WriteVtu(out_dir / "ring_theta0.vtu", at_foot);
  WriteVtu(out_dir / "ring_mid.vtu", at_mid);
  if (options.plot) {
    GnuplotSession& plotter = options.plotter ? *options.plotter : *own_plotter;
    plotter.Render({{out_dir / "guide_ring_k1.svg", PlotScript(table, steel.feet)}});
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& foot = k.points.front().k1_N_per_m;
  const auto& centre = k.points.back().k1_N_per_m;
  char line[400];
  std::snprintf(line, sizeof line,
                "ring: %d nodes, %zu elements; k1 at a foot k_rr %.4g k_zz %.4g k_rz %.4g N/m, at mid-segment "
                "k_rr %.4g k_zz %.4g k_rz %.4g N/m (%.3f s)",
                k.mesh.node_count(), k.mesh.elements.size(), foot(0, 0), foot(1, 1), foot(0, 1), centre(0, 0),
                centre(1, 1), centre(0, 1), seconds);
  log.Info(line);
  log.Verbose("ring: wrote " + (out_dir / "guide_ring_k1.csv").string() + ", ring_theta0.vtu, ring_mid.vtu" +
              (options.plot ? ", guide_ring_k1.svg" : ""));
}

}  // namespace simchair
