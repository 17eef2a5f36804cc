#include "characteristics/rainflow_count.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

RainflowCycle CycleOf(std::span<const double> h, std::size_t a, std::size_t b, double count) {
  const double x = h[a], y = h[b];
  return {std::abs(x - y), 0.5 * (x + y), count, a, b};
}

}  // namespace

std::vector<std::size_t> TurningPoints(std::span<const double> history, const std::string& where) {
  std::vector<std::size_t> points;
  const std::size_t n = history.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(history[i])) {
      std::ostringstream message;
      message << where << ": sample " << i << " is " << history[i] << ", expected a finite number";
      throw InputError(message.str());
    }
  }
  if (n == 0) return points;
  points.push_back(0);
  // `direction` is the sign of the last non-zero step; a reversal is where the
  // next non-zero step has the other sign. Equal neighbours (a plateau) do not
  // reverse, so a plateau's first sample is the turning point.
  int direction = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double step = history[i] - history[points.back()];
    if (step == 0.0) continue;
    const int sign = step > 0.0 ? 1 : -1;
    if (sign == direction) points.back() = i;  // still rising (falling): the extreme moves on
    else points.push_back(i);                 // the first move, or a reversal
    direction = sign;
  }
  return points;
}

std::vector<RainflowCycle> RainflowCount(std::span<const double> history, const std::string& where,
                                         std::size_t* residue_cycles) {
  const std::vector<std::size_t> turning = TurningPoints(history, where);
  std::vector<RainflowCycle> cycles;
  cycles.reserve(turning.size());
  // `stack` holds the points not yet discarded; stack[start] is S, the
  // standard's starting point (it moves only when a half cycle is counted, and
  // points before it are gone, so it is always stack.front() here).
  std::vector<std::size_t> stack;
  stack.reserve(turning.size());
  for (const std::size_t point : turning) {
    stack.push_back(point);
    // Step 2/3: X = the most recent range, Y = the one before it.
    while (stack.size() >= 3) {
      const std::size_t k = stack.size();
      const double X = std::abs(history[stack[k - 1]] - history[stack[k - 2]]);
      const double Y = std::abs(history[stack[k - 2]] - history[stack[k - 3]]);
      if (X < Y) break;
      if (k == 3) {
        // Step 5: Y contains S: a half cycle; discard S, the next point is S.
        cycles.push_back(CycleOf(history, stack[0], stack[1], 0.5));
        stack.erase(stack.begin());
      } else {
        // Step 4: a full cycle; discard Y's two points.
        cycles.push_back(CycleOf(history, stack[k - 3], stack[k - 2], 1.0));
        stack[k - 3] = stack[k - 1];
        stack.resize(k - 2);
      }
    }
  }
  // Step 6: the residue, every range not counted, as half cycles.
  for (std::size_t i = 1; i < stack.size(); ++i) cycles.push_back(CycleOf(history, stack[i - 1], stack[i], 0.5));
  if (residue_cycles != nullptr) *residue_cycles = stack.empty() ? 0 : stack.size() - 1;
  return cycles;
}

std::vector<RainflowCycle> RainflowCountClosed(std::span<const double> history, const std::string& where) {
  const std::size_t n = history.size();
  TurningPoints(history, where);  // finite check
  if (n < 2) return {};
  const std::size_t top = static_cast<std::size_t>(std::max_element(history.begin(), history.end()) - history.begin());
  // One period from the largest value back to it; turning points of that
  // sequence merge the runs the cut of the period had split.
  std::vector<double> rotated(n + 1);
  std::vector<std::size_t> index(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    index[i] = (top + i) % n;
    rotated[i] = history[index[i]];
  }
  std::vector<RainflowCycle> cycles = RainflowCount(rotated, where);
  for (RainflowCycle& c : cycles) {
    c.first = index[c.first];
    c.last = index[c.last];
  }
  // Starting and ending at the maximum, the residue is the largest range down
  // and up again: its two halves are one closed cycle.
  return cycles;
}

std::vector<RainflowCycle> MergeEqualCycles(std::vector<RainflowCycle> cycles) {
  std::stable_sort(cycles.begin(), cycles.end(), [](const RainflowCycle& a, const RainflowCycle& b) {
    return a.range != b.range ? a.range > b.range : a.mean < b.mean;
  });
  std::vector<RainflowCycle> merged;
  for (const RainflowCycle& c : cycles) {
    if (!merged.empty() && merged.back().range == c.range && merged.back().mean == c.mean)
      merged.back().count += c.count;
    else
      merged.push_back(c);
  }
  return merged;
}

std::vector<double> RangeHistogram(const std::vector<RainflowCycle>& cycles, std::size_t bins, double max_range) {
  std::vector<double> counts(bins, 0.0);
  if (bins == 0) return counts;
  if (!(max_range > 0.0))
    for (const RainflowCycle& c : cycles) max_range = std::max(max_range, c.range);
  if (!(max_range > 0.0)) {
    for (const RainflowCycle& c : cycles) counts[0] += c.count;
    return counts;
  }
  const double width = max_range / static_cast<double>(bins);
  for (const RainflowCycle& c : cycles) {
    const double position = std::ceil(c.range / width) - 1.0;
    const std::size_t bin = position <= 0.0 ? 0 : std::min(bins - 1, static_cast<std::size_t>(position));
    counts[bin] += c.count;
  }
  return counts;
}

}  // namespace simchair
