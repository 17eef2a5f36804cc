#include "core/plot_decimation.h"

#include <algorithm>
#include <stdexcept>

namespace simchair {

std::vector<Eigen::Index> EnvelopeRows(const Eigen::MatrixXd& values, std::size_t buckets) {
  if (buckets == 0) throw std::invalid_argument("EnvelopeRows: buckets must be positive");
  const Eigen::Index n = values.rows();
  std::vector<Eigen::Index> rows;
  if (n == 0) return rows;
  const Eigen::Index run = std::max<Eigen::Index>(1, (n + static_cast<Eigen::Index>(buckets) - 1) /
                                                         static_cast<Eigen::Index>(buckets));
  for (Eigen::Index begin = 0; begin < n; begin += run) {
    const Eigen::Index length = std::min(run, n - begin);
    const std::size_t first = rows.size();
    rows.push_back(begin);
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      Eigen::Index lo = 0, hi = 0;
      values.col(c).segment(begin, length).minCoeff(&lo);
      values.col(c).segment(begin, length).maxCoeff(&hi);
      rows.push_back(begin + lo);
      rows.push_back(begin + hi);
    }
    if (begin + length == n) rows.push_back(n - 1);
    std::sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end());
    rows.erase(std::unique(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end()), rows.end());
  }
  return rows;
}

}  // namespace simchair
