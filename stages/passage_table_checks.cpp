#include "stages/passage_table_checks.h"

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

// y(x) >= 0 in every row (within 1e-6 of its largest magnitude): a ring
// pushes, `expected` says how. Returns that slack for the checks after it.
double CheckNonNegative(const SpringTable& table, const std::string& name, const std::string& x_name,
                        const std::string& y_name, const std::string& expected) {
  const Eigen::VectorXd x = table.Column(x_name), y = table.Column(y_name);
  const double slack = 1e-6 * y.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (y(i) < -slack)
      throw InputError(name + ": " + Pair(x_name, x(i), y_name, y(i)) + " (data row " + std::to_string(i + 1) +
                       "): expected " + expected);
  return slack;
}

// A ring's force (moment) where its contact begins: zero, so that the
// switch into contact at depth 0 is continuous.
void CheckZeroAtFirstTouch(const std::string& name, const std::string& x_name, double x, const std::string& y_name,
                           double y, Eigen::Index row, double slack) {
  if (std::abs(y) > slack)
    throw InputError(name + ": " + Pair(x_name, x, y_name, y) + " (data row " + std::to_string(row + 1) +
                     "): expected 0 at first touch; a ring only pushes, from zero as the contact begins");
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
  const double slack =
      CheckNonNegative(table, name, "phi_rad", "M_Nm", "M_Nm >= 0, the ring pushing the hanger head back (phi up)");
  CheckMonotone(table, name, "phi_rad", "M_Nm", false,
                "M_Nm non-increasing in phi_rad: the further the head presses in (phi down), the larger the moment");
  Eigen::Index first_touch = 0;
  phi.maxCoeff(&first_touch);
  CheckZeroAtFirstTouch(name, "phi_rad", phi(first_touch), "M_Nm", M(first_touch), first_touch, slack);
  // The insert's own curve, which the passage reads (dynamics/hold_down_ring_contact.h).
  if (!table.HasColumn("depth_m") || !table.HasColumn("force_N")) return;
  const Eigen::VectorXd depth = table.Column("depth_m"), F = table.Column("force_N");
  const double F_slack =
      CheckNonNegative(table, name, "depth_m", "force_N", "force_N >= 0, the insert pushing the hanger head");
  CheckMonotone(table, name, "phi_rad", "force_N", false,
                "force_N non-decreasing in depth_m: the deeper the head presses in, the larger the force");
  CheckZeroAtFirstTouch(name, "depth_m", depth(first_touch), "force_N", F(first_touch), first_touch, F_slack);
}

void CheckGuideRingTable(const SpringTable& table, const std::string& name) {
  const Eigen::VectorXd depth = table.Column("depth_m"), F = table.Column("F_h_N");
  const double slack =
      CheckNonNegative(table, name, "depth_m", "F_h_N", "F_h_N >= 0, the ring pushing the arm back out");
  const bool gridded = table.HasColumn("offset_m");
  CheckMonotone(table, name, "depth_m", "F_h_N", true,
                "F_h_N non-decreasing in depth_m: the deeper the arm presses in, the larger the force",
                gridded ? "offset_m" : "");
  const Eigen::VectorXd block = gridded ? table.Column("offset_m") : Eigen::VectorXd::Zero(F.size());
  for (Eigen::Index i = 0; i < F.size(); ++i)
    if (depth(i) == 0.0 && (i == 0 || block(i) != block(i - 1)))
      CheckZeroAtFirstTouch(name, "depth_m", depth(i), "F_h_N", F(i), i, slack);
}

}  // namespace simchair
