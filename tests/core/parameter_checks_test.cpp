// The checks of the parameter types, once per type (core/parameter_checks.h,
// issue 28): the reference installation's values pass; a bad value is named
// by its key with the reader's words, and the installation reader reports
// exactly that message with the file and the table's path (one check, two
// front ends); what the rubber stage used to check again (the offsets given
// twice) is now the reader's, at load time.
#include "core/parameter_checks.h"

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "tests/core/reference_installation.h"

namespace simchair::parameter_checks_test {
namespace {

using ::testing::HasSubstr;

std::string ValidateError(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

std::string Edited(const std::string& from, const std::string& to) {
  std::string text = testing::ReferenceInstallationText();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ParameterChecks, TheReferenceInstallationIsValid) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_TRUE(IsValid(inst.hold_down_ring));
  EXPECT_TRUE(IsValid(inst.guide_ring));
  EXPECT_TRUE(IsValid(inst.guide_ring.steel));
  EXPECT_TRUE(IsValid(inst.hold_down_ring.model));
  for (const auto& [name, rubber] : inst.rubbers) EXPECT_TRUE(IsValid(rubber)) << name;
}

TEST(ParameterChecks, ValidateNamesTheTableTheKeyAndTheValue) {
  HoldDownRingParameters ring = LoadInstallation(testing::kReferenceInstallation).hold_down_ring;
  ring.insert_thickness_m = 0.0;
  EXPECT_FALSE(IsValid(ring));
  EXPECT_EQ(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
            "hold_down_ring.insert_thickness: got 0, expected a positive number");
  ring.insert_thickness_m = std::numeric_limits<double>::quiet_NaN();  // a setter can give what TOML cannot
  EXPECT_THAT(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
              HasSubstr("hold_down_ring.insert_thickness: got nan, expected a finite number"));
  ring.insert_thickness_m = 0.025;
  ring.model.depth_increments = 1;
  EXPECT_EQ(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
            "hold_down_ring.model.depth_increments: got 1, expected an integer in 2..10000");
  ring.model.depth_increments = 10;
  ring.model.dimension = 4;
  EXPECT_THAT(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
              HasSubstr("hold_down_ring.model.dimension: got 4, expected 2 (the 2-D plane-strain section model) or 3"));
}

// The reader's message is the check's, after the file's name.
TEST(ParameterChecks, TheReaderReportsTheChecksMessage) {
  const std::string file = testing::kReferenceInstallation.string() + ": ";
  EXPECT_EQ(testing::InstallationErrorOf(Edited("max_depth_fraction = 0.85", "max_depth_fraction = 0.95")),
            file + "hold_down_ring.model.max_depth_fraction: got 0.95, expected a fraction of the rubber thickness "
                   "below 0.9");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("feet = 12 ", "feet = 2 ")),
            file + "guide_ring.steel.feet: got 2, expected an integer in 3..360");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("arm_radius = 0.0445", "arm_radius = -0.0445")),
            file + "guide_ring.arm_radius: got -0.0445, expected a positive number");
}

TEST(ParameterChecks, AnOffsetGivenTwiceIsRefusedWhenTheFileIsRead) {
  const std::string text = Edited("thickness = 0.020 ", "thickness = 0.020\napproach_offsets = [0.0, 0.02, 0.0] #");
  EXPECT_EQ(testing::InstallationErrorOf(text), testing::kReferenceInstallation.string() +
                                                    ": guide_ring.cushion.approach_offsets: offset 0 m given twice");
}

// The carrier's and its path's types (core/parameter_checks_carrier.cpp).
TEST(ParameterChecks, TheReferenceCarrierIsValid) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_TRUE(IsValid(inst.rope));
  EXPECT_TRUE(IsValid(inst.bull_wheel));
  EXPECT_TRUE(IsValid(inst.liner));
  EXPECT_TRUE(IsValid(inst.grip));
  EXPECT_TRUE(IsValid(inst.grip.section_aa));
  EXPECT_TRUE(IsValid(inst.hanger_chair));
  EXPECT_TRUE(IsValid(inst.seats));
}

TEST(ParameterChecks, ACarrierValueIsNamedByItsKey) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  RopeParameters rope = inst.rope;
  rope.tension_N = -1.0;
  EXPECT_EQ(ValidateError([&] { Validate(rope, "rope"); }), "rope.tension: got -1, expected a positive number");
  rope.tension_N = 180e3;
  rope.speeds_m_per_s = {1.4, 2.6, 1.4};
  EXPECT_EQ(ValidateError([&] { Validate(rope, "rope"); }),
            "rope.speeds[2]: got 1.4 m/s, also speeds[0]; expected each speed once");
  BullWheelParameters wheel = inst.bull_wheel;
  wheel.entry_ramp_length_m = 4.0;  // the reference's half arc is 3.77 m
  EXPECT_THAT(ValidateError([&] { Validate(wheel, "bull_wheel"); }),
              HasSubstr("bull_wheel.entry.ramp_length: got 4 m, expected at most half the arc on the wheel"));
  wheel = inst.bull_wheel;
  wheel.entry_switch = BullWheelParameters::Switch::kPaper;
  EXPECT_THAT(ValidateError([&] { Validate(wheel, "bull_wheel"); }),
              HasSubstr("bull_wheel.entry.transition_length: got 0.3 m with switch = \"paper\""));
  LinerParameters liner = inst.liner;
  liner.swing_damping_Nms_per_rad = -2.0;
  EXPECT_EQ(ValidateError([&] { Validate(liner, "liner"); }), "liner.swing_damping: got -2, expected a number >= 0");
  GripParameters grip = inst.grip;
  grip.section_aa.K_t_shear = 0.5;
  EXPECT_EQ(ValidateError([&] { Validate(grip, "grip"); }),
            "grip.section_aa.K_t_shear: got 0.5, expected a stress concentration factor >= 1 (default 1)");
  grip.section_aa.K_t_shear = 1.3;
  grip.I_G1_1(2, 2) = 1.0;  // larger than 0.14 + 0.16: no rigid body
  EXPECT_THAT(ValidateError([&] { Validate(grip, "grip"); }),
              HasSubstr("grip.inertia: got [0.14, 0.16, 1], expected the principal moments of a physical body"));
  HangerChairParameters hanger_chair = inst.hanger_chair;
  hanger_chair.mass_kg = 0.0;
  EXPECT_EQ(ValidateError([&] { Validate(hanger_chair, "hanger_chair"); }),
            "hanger_chair.mass: got 0, expected a positive number");
  SeatParameters seats = inst.seats;
  seats.lateral_m.clear();
  EXPECT_EQ(ValidateError([&] { Validate(seats, "seats"); }), "seats.lateral: got 0 values, expected at least 1");
  seats = inst.seats;
  seats.height_m = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidateError([&] { Validate(seats, "seats"); }), HasSubstr("seats.height: got inf, expected a finite number"));
}

TEST(ParameterChecks, TheReaderReportsTheCarrierChecksMessage) {
  const std::string file = testing::kReferenceInstallation.string() + ": ";
  EXPECT_EQ(testing::InstallationErrorOf(Edited("diameter = 0.040 ", "diameter = 0.0 ")),
            file + "rope.diameter: got 0, expected a positive number");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("speeds = [1.4, 1.8,", "speeds = [1.4, 1.4,")),
            file + "rope.speeds[1]: got 1.4 m/s, also speeds[0]; expected each speed once");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("lift = 0.006 ", "lift = -0.006 ")),
            file + "bull_wheel.entry.lift: got -0.006, expected a number >= 0");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("K_t_normal = 1.6 ", "K_t_normal = 0.9 ")),
            file + "grip.section_aa.K_t_normal: got 0.9, expected a stress concentration factor >= 1 (default 1)");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("mass = 159.13 ", "mass = -1.0 ")),
            file + "hanger_chair.mass: got -1, expected a positive number");
}

// The run sections' types (core/parameter_checks_cases.cpp).
TEST(ParameterChecks, TheReferenceRunSectionsAreValid) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_TRUE(IsValid(inst.simulation));
  for (const LoadCase& lc : inst.load_cases) EXPECT_TRUE(IsValid(lc)) << lc.id;
  EXPECT_TRUE(inst.fatigue.present);
  EXPECT_TRUE(IsValid(inst.fatigue));
}

TEST(ParameterChecks, ARunSectionValueIsNamedByItsKey) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  SimulationControls sim = inst.simulation;
  sim.entry_swing_phases = 361;
  EXPECT_EQ(ValidateError([&] { Validate(sim, "simulation"); }),
            "simulation.entry_swing_phases: got 361, expected an integer in 0..360");
  sim = inst.simulation;
  sim.output_interval_s = 0.0;
  EXPECT_EQ(ValidateError([&] { Validate(sim, "simulation"); }),
            "simulation.output_interval: got 0, expected a positive number");
  LoadCase lc = inst.load_cases.at(2);
  lc.payload.at(1).mass_kg = -5.0;
  EXPECT_EQ(ValidateError([&] { Validate(lc, "load_cases[2]"); }),
            "load_cases[2].payload[1].mass: got -5, expected a positive number");
  FatigueParameters fatigue = inst.fatigue;
  fatigue.hours_per_year = 9000.0;
  EXPECT_EQ(ValidateError([&] { Validate(fatigue, "fatigue"); }),
            "fatigue.hours_per_year: got 9000, expected at most 8784 (a leap year)");
  fatigue = inst.fatigue;
  fatigue.spectrum.at(1).share = 1.5;
  EXPECT_EQ(ValidateError([&] { Validate(fatigue, "fatigue"); }),
            "fatigue.spectrum[1].share: got 1.5, expected a share of passages 0..1");
  fatigue = inst.fatigue;
  fatigue.spectrum.at(1).share += 0.1;
  EXPECT_THAT(ValidateError([&] { Validate(fatigue, "fatigue"); }), HasSubstr("fatigue.spectrum: the shares sum to 1.1"));
  fatigue = inst.fatigue;
  fatigue.sn_points = {{1e6, 200e6}, {1e7, 250e6}};
  EXPECT_THAT(ValidateError([&] { Validate(fatigue, "fatigue"); }),
              HasSubstr("], expected more cycles and a smaller range than the point before"));
}

TEST(ParameterChecks, TheReaderReportsTheRunSectionsChecksMessage) {
  const std::string file = testing::kReferenceInstallation.string() + ": ";
  EXPECT_EQ(testing::InstallationErrorOf(Edited("entry_swing_phases = 0 ", "entry_swing_phases = -1 ")),
            file + "simulation.entry_swing_phases: got -1, expected an integer in 0..360");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("hours_per_year = 1500.0 ", "hours_per_year = 9000.0 ")),
            file + "fatigue.hours_per_year: got 9000, expected at most 8784 (a leap year)");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("{ load_case = 3, speed = 2.6, share = 0.10 }",
                                                "{ load_case = 3, speed = 2.6, share = -0.10 }")),
            file + "fatigue.spectrum[1].share: got -0.1, expected a number >= 0");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("delta_sigma_c = 160.0e6 ", "sn_points = [] ")),
            file + "fatigue.sn_points: got 0 points, expected at least 2 [cycles, range_Pa]");
}

}  // namespace
}  // namespace simchair::parameter_checks_test
