#include "dynamics/passage_table_checks.h"

#include <algorithm>

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

std::string Pair(const std::string& x_name, double x, const std::string& y_name, double y) {
  std::ostringstream s;
  s.precision(6);
  s << y_name << " = " << y << " at " << x_name << " = " << x;
  return s.str();
}

// y(x) must not fall (rising) or rise (!rising) by more than `slack` between rows.
// A grid's rows are compared within each block of its first column only.
void CheckMonotone(const SpringTable& table, const std::string& name, const std::string& x_name,
                   const std::string& y_name, bool rising, const std::string& expected,
                   const std::string& block_column = "") {
  const Eigen::VectorXd x = table.Column(x_name), y = table.Column(y_name);
  const Eigen::VectorXd block = block_column.empty() ? Eigen::VectorXd::Zero(y.size()) : table.Column(block_column);
  const double slack = 1e-6 * y.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 1; i < y.size(); ++i) {
    if (block(i) != block(i - 1)) continue;
    const double step = rising ? y(i - 1) - y(i) : y(i) - y(i - 1);
    if (step > slack)
      throw InputError(name + ": " + y_name + " " + (rising ? "falls" : "rises") + " from " +
                       Pair(x_name, x(i - 1), y_name, y(i - 1)) + " to " + Pair(x_name, x(i), y_name, y(i)) +
                       " (data rows " + std::to_string(i) + ", " + std::to_string(i + 1) + "); expected " + expected);
  }
}

}  // namespace

void CheckLinerTable(const SpringTable& table, const std::string& name) {
  const Eigen::VectorXd phi = table.Column("phi_rad"), M = table.Column("M_Nm");
  const double slack = 0.01 * M.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < M.size(); ++i) {
    if ((phi(i) > 0.0 && M(i) > slack) || (phi(i) < 0.0 && M(i) < -slack))
      throw InputError(name + ": " + Pair("phi_rad", phi(i), "M_Nm", M(i)) + " (data row " + std::to_string(i + 1) +
                       "): expected the liner's righting moment, M_Nm <= 0 for phi_rad > 0 and >= 0 for phi_rad < 0 "
                       "(docs/conventions.md); with the sign flipped the liner would push the chair over");
  }
}

void CheckHoldDownTable(const SpringTable& table, const std::string& name) {
  const Eigen::VectorXd phi = table.Column("phi_rad"), M = table.Column("M_Nm");
  const double slack = 1e-6 * M.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < M.size(); ++i)
    if (M(i) < -slack)
      throw InputError(name + ": " + Pair("phi_rad", phi(i), "M_Nm", M(i)) + " (data row " + std::to_string(i + 1) +
                       "): expected M_Nm >= 0, the ring pushing the hanger head back (phi up)");
  CheckMonotone(table, name, "phi_rad", "M_Nm", false,
                "M_Nm non-increasing in phi_rad: the further the head presses in (phi down), the larger the moment");
}

void CheckGuideRingTable(const SpringTable& table, const std::string& name) {
  const Eigen::VectorXd depth = table.Column("depth_m"), F = table.Column("F_h_N");
  const double slack = 1e-6 * F.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < F.size(); ++i)
    if (F(i) < -slack)
      throw InputError(name + ": " + Pair("depth_m", depth(i), "F_h_N", F(i)) + " (data row " +
                       std::to_string(i + 1) + "): expected F_h_N >= 0, the ring pushing the arm back out");
  const bool gridded = std::find(table.columns.begin(), table.columns.end(), "offset_m") != table.columns.end();
  CheckMonotone(table, name, "depth_m", "F_h_N", true,
                "F_h_N non-decreasing in depth_m: the deeper the arm presses in, the larger the force",
                gridded ? "offset_m" : "");
}

}  // namespace simchair
