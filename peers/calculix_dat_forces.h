// CalculiX's printed total reaction forces: the blocks that *NODE PRINT,
// TOTALS=ONLY writes into job.dat,
//   " total force (fx,fy,fz) for set NAME and time  0.1000000E+00"
//   (a blank line)
//   "  fx fy fz"
// one per converged increment. Read by the rubber peers (the indenter's
// force, 2-D and 3-D) to compare ccx's curve with simchair's.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace simchair {

struct CalculixTotalForce {
  double time = 0.0;         // the step's time (load factor) of the increment
  Eigen::Vector3d force_N;   // RF summed over the set, as ccx prints it
};

// Every block of `set_name` in order; SolverError (naming the line) when a
// block cannot be read or there is none.
std::vector<CalculixTotalForce> ParseCalculixTotalForces(std::string_view dat_text, const std::string& set_name);

// ccx's increments (times in (0, 1], its own step control) resampled at
// t = i/n, i = 1..n, where simchair's fixed-increment curve has its rows: the
// quadratic through the three nearest, (0, 0) included -- a chord would sit
// ~2 % above the convex start of an indentation curve.
template <typename Vector>
std::vector<Vector> ResampledAtEqualSteps(const std::vector<double>& times, const std::vector<Vector>& values, int n) {
  std::vector<double> T{0.0};
  std::vector<Vector> F{Vector::Zero()};
  T.insert(T.end(), times.begin(), times.end());
  F.insert(F.end(), values.begin(), values.end());
  std::vector<Vector> out;
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    size_t k = 1;
    while (k + 1 < T.size() && T[k] < t - 1e-12) ++k;
    Vector f = F[k];
    if (T.size() >= 3) {  // else ccx made one increment
      const size_t a = std::min(k - 1, T.size() - 3);
      f.setZero();
      for (size_t p = a; p < a + 3; ++p) {
        double l = 1.0;
        for (size_t q = a; q < a + 3; ++q)
          if (q != p) l *= (t - T[q]) / (T[p] - T[q]);
        f += l * F[p];
      }
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace simchair
