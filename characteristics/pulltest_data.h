// The liner pull test of paper Fig. 5: measured points (pull force F at angle
// gamma, side swing phi, chair angle beta, at a rope tension) and the carrier
// geometry and weights that Eq. (2) needs to turn each point into the liner's
// moment on the grip.
//
// The CSV has the header
//   series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg
// (any column order, further columns ignored, "#" comment lines and blank lines
// skipped); each series is one rope tension. The geometry TOML holds the
// names of Eq. (2): G1, r1, phi1_deg, G2, r2, phi2_deg, G3, r2p (= r2'),
// phi2s_deg (= phi2*), r3, r3p (= r3'), l. In memory every angle is radians.
// Every malformed value is an InputError naming file, line, column and value.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace simchair {

struct PullTestPoint {
  int series = 0;
  double rope_tension_N = 0.0;
  double F_pull_N = 0.0;     // F_Zug of Eq. (2)
  double gamma_rad = 0.0;    // direction of the pull
  double phi_rad = 0.0;      // side swing of the grip
  double beta_rad = 0.0;     // chair angle of Eq. (2) (not the torsion coordinate)
  int line = 0;              // 1-based line in the CSV, for messages
};

struct PullTest {
  std::string file_name;
  std::vector<PullTestPoint> points;
  std::vector<std::string> warnings;  // accepted but suspicious rows (a duplicate), "file:line: ..."

  // The distinct series ids with their rope tension, in order of first appearance.
  std::vector<std::pair<int, double>> Series() const;
};

// Carrier geometry and weights of Eq. (2); G in N, lengths in m, angles in rad.
struct PullTestGeometry {
  double G1_N = 0.0, r1_m = 0.0, phi1_rad = 0.0;
  double G2_N = 0.0, r2_m = 0.0, phi2_rad = 0.0;
  double G3_N = 0.0, r2p_m = 0.0, phi2s_rad = 0.0;
  double r3_m = 0.0, r3p_m = 0.0, l_m = 0.0;
};

// Reads and validates the CSV: every cell numeric and finite, series an
// integer, one positive rope tension per series, at least `minimum_points`
// points in all and phi not all equal (within a series neither).
PullTest ReadPullTest(const std::filesystem::path& file, int minimum_points = 8);
PullTest ParsePullTest(std::string_view text, const std::string& file_name, int minimum_points = 8);

PullTestGeometry ReadPullTestGeometry(const std::filesystem::path& file);
PullTestGeometry ParsePullTestGeometry(std::string_view toml_text, const std::string& file_name);

}  // namespace simchair
