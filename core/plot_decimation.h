// Which samples of a long time series a plot needs: the series is cut into
// `buckets` runs of consecutive samples, and each run keeps its first sample
// and those where a column is smallest or largest. A line through the kept
// rows draws the same envelope as one through all of them -- no peak is lost
// -- in a few thousand rows instead of ~10 000 (a 1 ms passage), which is
// what gnuplot's reading and drawing time goes with.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace simchair {

// Row indices into `values` (samples x columns), ascending, without
// duplicates, always including the first and the last row. At most
// buckets * (2 columns + 1) + 1 rows.
std::vector<Eigen::Index> EnvelopeRows(const Eigen::MatrixXd& values, std::size_t buckets);

}  // namespace simchair
