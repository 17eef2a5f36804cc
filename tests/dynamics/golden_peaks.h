// Golden peak files of the passage regression tests (deal.II style: the
// output checked in beside the test, the tolerance stated by the caller).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "stages/simulate_stage.h"
#include "tests/support/golden_file.h"

namespace simchair::testing {

// Golden peak files (tests/dynamics/golden/*.csv: name,value,t_s,phase):
// every peak of one passage against the file, to `relative` of each value
// plus `relative` of the largest peak of the same unit (N, N m; 1e-3 of
// `relative` rad for the angles); the peak times to 2 ms where the value is
// well above that floor. SIMCHAIR_UPDATE_GOLDEN=1 rewrites the file instead
// (the test is then skipped): a change of golden numbers is a reviewed commit.
inline void ExpectPeaksMatchGoldenFile(const PassageSummary& summary, const std::string& name, double relative,
                                       const std::string& header) {
  const std::filesystem::path file = std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/golden" / name;
  std::vector<PeakValue> ours = summary.peaks;
  ours.push_back(summary.phi_min);
  ours.push_back(summary.phi_max);
  if (UpdatingGoldenFiles()) {
    std::ostringstream out;
    out << "# " << header << "\n" << "name,value,t_s,phase\n";
    out.precision(17);
    for (const PeakValue& v : ours) out << v.name << ',' << v.value << ',' << v.t_s << ',' << static_cast<int>(v.phase) << '\n';
    WriteGoldenFile(file, out.str());
    GTEST_SKIP() << "golden file rewritten";
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::map<std::string, std::pair<double, double>> golden;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
    std::stringstream s(line);
    std::string key, value, t;
    std::getline(s, key, ',');
    std::getline(s, value, ',');
    std::getline(s, t, ',');
    golden[key] = {std::stod(value), std::stod(t)};
  }
  ASSERT_EQ(golden.size(), ours.size()) << file;
  auto ends_with = [](const std::string& a, const char* b) { return a.size() >= std::strlen(b) && a.ends_with(b); };
  double scale_N = 0.0, scale_Nm = 0.0;
  for (const auto& [key, v] : golden) {
    if (ends_with(key, "_N")) scale_N = std::max(scale_N, std::abs(v.first));
    if (ends_with(key, "_Nm")) scale_Nm = std::max(scale_Nm, std::abs(v.first));
  }
  for (const PeakValue& v : ours) {
    ASSERT_TRUE(golden.count(v.name)) << v.name;
    const double g = golden[v.name].first;
    const double floor = ends_with(v.name, "_N") ? relative * scale_N
                         : ends_with(v.name, "_Nm") ? relative * scale_Nm
                                                    : 1e-3 * relative;
    EXPECT_NEAR(v.value, g, relative * std::abs(g) + floor) << v.name;
    if (std::abs(g) > 100.0 * floor) {
      EXPECT_NEAR(v.t_s, golden[v.name].second, 2e-3) << v.name;
    }
  }
}


}  // namespace simchair::testing
