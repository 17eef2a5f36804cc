// CalculiX's printed total reaction forces: the blocks that *NODE PRINT,
// TOTALS=ONLY writes into job.dat,
//   " total force (fx,fy,fz) for set NAME and time  0.1000000E+00"
//   (a blank line)
//   "  fx fy fz"
// one per converged increment. Read by the rubber peers (the indenter's
// force, 2-D and 3-D) to compare ccx's curve with simchair's.
#pragma once

#include <Eigen/Core>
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

}  // namespace simchair
