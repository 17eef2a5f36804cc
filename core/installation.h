// The installation model: a chair lift's bull-wheel station, carrier and load
// cases, parsed strictly from a TOML file (docs/installation-schema.md lists
// every key with its unit) into the parameter types of
// core/installation_parameters.h, each value checked once, here. All values
// are SI (m, kg, s, N, Pa) and angles are radians, whatever the file's `_deg`
// keys say.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/installation_parameters.h"

namespace simchair {

struct Installation {
  std::filesystem::path source;             // the TOML file it came from (absolute)
  std::string name;
  RopeParameters rope;
  BullWheelParameters bull_wheel;
  LinerParameters liner;
  GripParameters grip;
  HangerChairParameters hanger_chair;
  SeatParameters seats;
  HoldDownRingParameters hold_down_ring;
  GuideRingParameters guide_ring;
  std::map<std::string, RubberMaterial> rubbers;
  std::vector<LoadCase> load_cases;
  SimulationControls simulation;
  FatigueParameters fatigue;                // present only with a [fatigue] table
  std::vector<SensitivityInput> sensitivity;  // [sensitivity] inputs; empty without the table
  // Accepted but unusual values (a speed outside the usual band): each
  // command that reads the file logs them as warnings.
  std::vector<std::string> warnings;

  // Canonical text of a table, array, array element or value of the file by
  // its dotted path ("guide_ring.steel", "rubbers.hold_down_rubber",
  // "load_cases", "load_cases[2]", "rope.tension"), as written
  // (defaults not added), for input hashes: comments, formatting and key order
  // do not change it. A path absent from the file gives "".
  std::map<std::string, std::string> canonical_sections;
  std::string CanonicalSection(const std::string& dotted_path) const;
  // The same for a table without some of its own value keys (a stage that
  // reads a rubber's elastic constants but not its loss_factor): exactly the
  // text the table would have without them, so that leaving such a key out of
  // the file or out of the stage's reading gives the same hash.
  std::string CanonicalSectionExcept(const std::string& dotted_path, const std::vector<std::string>& leaves) const;

  const LoadCase& FindLoadCase(int id) const;  // throws InputError naming the ids there are
};

// Rope speeds simchair models. A chair lift's rope runs at 0.5 .. 7 m/s
// (fixed grips up to ~2.8, detachables to ~6); outside that band a run warns.
// Below 0.2 m/s a passage lasts minutes of simulated time and its time series
// grows past any useful size; above 12 m/s the entry jolt is beyond what the
// model's contact tables were derived for: both are refused as bad input.
inline constexpr double kUsualRopeSpeedMin_m_per_s = 0.5;
inline constexpr double kUsualRopeSpeedMax_m_per_s = 7.0;
inline constexpr double kMinimumRopeSpeed_m_per_s = 0.2;
inline constexpr double kMaximumRopeSpeed_m_per_s = 12.0;

// Initial side swing phi0 (load cases' phi0_deg, simulate --phi0-deg): at most
// this many degrees either way (Table 1's largest is ~6 deg).
inline constexpr double kMaximumPhi0_deg = 45.0;

// Throws InputError "<what> = V m/s: expected ..." for a speed outside
// kMinimum .. kMaximumRopeSpeed (or not finite); returns a warning text for a
// speed outside the usual band, else "".
std::string CheckRopeSpeed(double speed_m_per_s, const std::string& what);

// Parses and validates; every failure is an InputError naming the file, the
// key path, the value and what was expected (syntax errors: line and column).
Installation LoadInstallation(const std::filesystem::path& file);
Installation ParseInstallation(std::string_view toml_text, const std::filesystem::path& file);

}  // namespace simchair
