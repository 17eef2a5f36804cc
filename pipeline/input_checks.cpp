#include "pipeline/input_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "characteristics/pulltest_data.h"
#include "core/error.h"
#include "dynamics/passage_simulation.h"
#include "meshes/beam_section.h"
#include "stages/fit_liner_stage.h"

namespace simchair {

namespace {

// InputError naming the first spectrum entry whose speed is none of rope.speeds.
void CheckSpectrumSpeeds(const Installation& installation) {
  const std::vector<double>& speeds = installation.rope.speeds_m_per_s;
  for (std::size_t i = 0; i < installation.fatigue.spectrum.size(); ++i) {
    const FatigueSpectrumEntry& e = installation.fatigue.spectrum[i];
    if (std::any_of(speeds.begin(), speeds.end(),
                    [&](double v) { return std::abs(v - e.speed_m_per_s) <= 1e-9 * e.speed_m_per_s; }))
      continue;
    std::ostringstream message;
    message << installation.source.string() << ": fatigue.spectrum[" << i << "] (load case " << e.load_case_id
            << "): speed = " << e.speed_m_per_s << " m/s is none of rope.speeds (";
    for (std::size_t k = 0; k < speeds.size(); ++k) message << (k ? ", " : "") << speeds[k];
    message << " m/s); expected one of them, the speed of a passage the run simulates";
    throw InputError(message.str());
  }
}

}  // namespace

void CheckStageInputs(const Installation& installation, const StageInputChecks& checks) {
  const GuideRingSteelParameters& steel = installation.guide_ring.steel;
  const std::string file = installation.source.string() + ": ";
  // Poisson's ratio enters only the tube's shear coefficient; a bad material
  // is the reader's error already.
  const double nu = steel.shear_modulus_Pa > 0.0 ? steel.youngs_modulus_Pa / (2.0 * steel.shear_modulus_Pa) - 1.0 : 0.3;
  BeamSectionFromDesignation(steel.ring_section, nu, file + "guide_ring.steel.ring_section");
  BeamSectionFromDesignation(steel.foot_section, nu, file + "guide_ring.steel.foot_section");
  // The rubber cushion is modelled around a round tube.
  CircularTubeDimensionsOf(steel.ring_section, file + "guide_ring.steel.ring_section (the rubber cushion model)");
  // The fit-liner stage's inputs, read as it reads them (12 points at least).
  ReadPullTest(installation.liner.pulltest, 12);
  ReadPullTestGeometry(installation.liner.pulltest_geometry);
  CheckLinerTensionRange(installation, checks.allow_tension_extrapolation);
  if (installation.fatigue.present && checks.spectrum_speeds_in_rope_speeds) CheckSpectrumSpeeds(installation);
}

void CheckPassages(const Installation& installation, const std::vector<int>& load_case_ids,
                   const std::vector<double>& speeds_m_per_s) {
  for (const int id : load_case_ids)
    for (const double v : speeds_m_per_s) {
      PassageOptions options;
      options.load_case_id = id;
      options.speed_m_per_s = v;
      CheckPassageInputs(installation, options);
    }
}

void CheckEachPassageOnce(const std::vector<int>& load_case_ids, const std::vector<double>& speeds_m_per_s) {
  for (std::size_t i = 0; i < load_case_ids.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (load_case_ids[i] == load_case_ids[j])
        throw InputError("--load-cases: load case " + std::to_string(load_case_ids[i]) +
                         " is given twice; expected each load case once");
  for (std::size_t i = 0; i < speeds_m_per_s.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (speeds_m_per_s[i] == speeds_m_per_s[j]) {
        char shortest[40];
        const auto end = std::to_chars(shortest, shortest + sizeof(shortest), speeds_m_per_s[i]).ptr;
        throw InputError("--speeds: " + std::string(shortest, end) + " m/s is given twice; expected each speed once");
      }
}

}  // namespace simchair
