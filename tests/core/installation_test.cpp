// The installation parser: the reference file parses into the documented
// values, and every kind of bad input gives an error that names the file, the
// key path, the value and what was expected.
#include "core/installation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <tuple>

#include "core/error.h"
#include "tests/core/reference_installation.h"

namespace simchair::installation_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::filesystem::path& kReference = testing::kReferenceInstallation;

std::string ReferenceText() { return testing::ReferenceInstallationText(); }

// The reference text with the first occurrence of `from` replaced by `to`.
std::string Edited(const std::string& from, const std::string& to) {
  std::string text = ReferenceText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string ErrorOf(const std::string& text) { return testing::InstallationErrorOf(text); }

TEST(Installation, ReferenceParsesIntoSiValues) {
  const Installation inst = LoadInstallation(kReference);
  EXPECT_EQ(inst.load_cases.size(), 6u);
  EXPECT_DOUBLE_EQ(inst.rope.tension_N, 180.0e3);
  EXPECT_DOUBLE_EQ(inst.bull_wheel.wrap_angle_rad, std::numbers::pi);
  // Derived from the insert's placement (placed for -6.5 deg, rounded to 1 um; data/reference/SOURCE.md).
  EXPECT_NEAR(inst.hold_down_ring.contact_angle_rad, -6.5 * std::numbers::pi / 180.0, 1e-5);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.insert_radius_m, 2.498556);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.insert_normal_rad, 30.944 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.lead_in_angle_rad, 5.0 * std::numbers::pi / 180.0);  // issue 27
  EXPECT_DOUBLE_EQ(inst.guide_ring.lead_in_angle_rad, 10.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.rubber.loss_factor, 0.05);
  EXPECT_DOUBLE_EQ(inst.guide_ring.steel.height_m, -0.904563);
  EXPECT_DOUBLE_EQ(inst.guide_ring.steel.youngs_modulus_Pa, 210.0e9);
  EXPECT_EQ(inst.guide_ring.steel.feet, 12);
  EXPECT_DOUBLE_EQ(inst.guide_ring.position_rad, 15.0 * std::numbers::pi / 180.0);  // default: mid-segment
  EXPECT_EQ(inst.hold_down_ring.rubber.model, RubberMaterial::Model::kMooneyRivlin);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.rubber.c01_Pa, 0.14e6);
  EXPECT_DOUBLE_EQ(inst.guide_ring.rubber.ShearModulus_Pa(), 0.8e6);
  EXPECT_DOUBLE_EQ(inst.grip.I_G1_1(1, 1), 0.16);
  const LoadCase& lc3 = inst.FindLoadCase(3);
  ASSERT_EQ(lc3.payload.size(), 2u);
  EXPECT_EQ(lc3.payload[0].seat, 0);
  EXPECT_DOUBLE_EQ(lc3.payload[0].p_AP.x(), 0.81);
  EXPECT_DOUBLE_EQ(lc3.payload[0].p_AP.z(), -1.80);
  EXPECT_FALSE(lc3.payload[1].IsPassenger());
  EXPECT_DOUBLE_EQ(lc3.payload[1].p_AP.y(), 0.10);
  // Paths are relative to the file.
  EXPECT_EQ(inst.liner.pulltest, kReference.parent_path() / "pulltest/liner-pulltest.csv");
}

TEST(Installation, CanonicalSectionsIgnoreCommentsAndTrackValues) {
  const Installation a = ParseInstallation(ReferenceText(), kReference);
  const Installation b = ParseInstallation(Edited("feet = 12 ", "feet = 12 # another comment\n#"), kReference);
  EXPECT_EQ(a.CanonicalSection("guide_ring.steel"), b.CanonicalSection("guide_ring.steel"));
  const Installation c = ParseInstallation(Edited("feet = 12", "feet = 16"), kReference);
  EXPECT_NE(a.CanonicalSection("guide_ring.steel"), c.CanonicalSection("guide_ring.steel"));
  EXPECT_EQ(a.CanonicalSection("liner"), c.CanonicalSection("liner"));
  EXPECT_EQ(a.CanonicalSection("no.such.table"), "");
}

TEST(InstallationErrors, UnknownKey) {
  EXPECT_THAT(ErrorOf(Edited("feet = 12", "feet = 12\nfoots = 3")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("guide_ring.steel.foots"), HasSubstr("unknown key"),
                    HasSubstr("3")));
}

// Issue 15: a misspelled key or table was reported as the right one missing.
// The unknown key is named with the nearest key the reader knows there.
TEST(InstallationErrors, MisspelledKeyNamesTheNearestValidKey) {
  EXPECT_THAT(ErrorOf(Edited("load_points = 31", "load_point = 31")),
              AllOf(HasSubstr("saloberkopf-like.toml: guide_ring.steel.load_point: unknown key (value 31)"),
                    HasSubstr("did you mean 'load_points'?")));
  EXPECT_THAT(ErrorOf(Edited("[guide_ring.cushion]", "[guide_ring.cusion]")),
              AllOf(HasSubstr("guide_ring.cusion: unknown key (value a table)"), HasSubstr("did you mean 'cushion'?")));
  // An optional key misspelled: found when the table is finished.
  EXPECT_THAT(ErrorOf(Edited("load_points = 31", "load_points = 31\nelements_per_segmnt = 12")),
              AllOf(HasSubstr("guide_ring.steel.elements_per_segmnt: unknown key (value 12)"),
                    HasSubstr("did you mean 'elements_per_segment'?")));
  EXPECT_THAT(ErrorOf(Edited("initial_state = \"entry\"", "initial_state = \"entry\"\noutput_intervall = 0.01")),
              AllOf(HasSubstr("simulation.output_intervall: unknown key"), HasSubstr("did you mean 'output_interval'?")));
  // A whole section misspelled at the top level.
  EXPECT_THAT(ErrorOf(Edited("[simulation]", "[simulaton]")),
              AllOf(HasSubstr("simulaton: unknown key"), HasSubstr("did you mean 'simulation'?")));
  // Nothing near: no guess.
  EXPECT_THAT(ErrorOf(Edited("feet = 12", "feet = 12\ncolour = 3")),
              AllOf(HasSubstr("guide_ring.steel.colour: unknown key"), ::testing::Not(HasSubstr("did you mean"))));
}

// Rope speeds: refused outside the modelled range, warned outside the usual band.
TEST(InstallationErrors, RopeSpeedsOutsideTheModelledRange) {
  EXPECT_THAT(ErrorOf(Edited("speeds = [1.4, 1.8, 2.2, 2.6, 2.8]", "speeds = [1.4, 0.05]")),
              AllOf(HasSubstr("rope.speeds[1] = 0.05 m/s: expected a rope speed of 0.2 .. 12 m/s")));
  EXPECT_THAT(ErrorOf(Edited("speed = 2.6 ", "speed = 1e308 ")), HasSubstr("rope.speed = 1e+308 m/s"));
  const Installation slow = ParseInstallation(Edited("speeds = [1.4, 1.8, 2.2, 2.6, 2.8]", "speeds = [0.3, 2.6]"),
                                              kReference);
  ASSERT_EQ(slow.warnings.size(), 1u);
  EXPECT_THAT(slow.warnings[0], HasSubstr("rope.speeds[0]: 0.3 m/s is outside the usual chair-lift range 0.5 .. 7 m/s"));
  EXPECT_TRUE(ParseInstallation(ReferenceText(), kReference).warnings.empty());
}

// The passage's entry and exit, initial state and envelope (docs/dynamics.md).
TEST(Installation, EntryExitAndInitialStateKeysAndTheirDefaults) {
  const Installation reference = ParseInstallation(ReferenceText(), kReference);
  EXPECT_EQ(reference.bull_wheel.entry_transition_length_m, 0.30);
  EXPECT_EQ(reference.bull_wheel.entry_switch, BullWheelParameters::Switch::kMomentum);
  EXPECT_EQ(reference.simulation.initial_state, SimulationControls::InitialState::kEntry);
  EXPECT_EQ(reference.simulation.entry_swing_phases, 0);
  // Without the keys: the finite transition, the entry state, no envelope.
  std::string bare = Edited("transition_length = 0.30", "");
  for (const char* key : {"switch = \"momentum\"", "initial_state = \"entry\"", "entry_swing_phases = 0"}) {
    bare.replace(bare.find(key), std::string(key).size(), "");
  }
  const Installation defaults = ParseInstallation(bare, kReference);
  EXPECT_EQ(defaults.bull_wheel.entry_transition_length_m, 0.30);
  EXPECT_EQ(defaults.bull_wheel.entry_switch, BullWheelParameters::Switch::kMomentum);
  EXPECT_EQ(defaults.simulation.initial_state, SimulationControls::InitialState::kEntry);
  // The paper's switch is sudden: no transition unless one is asked for (an error then).
  const Installation paper = ParseInstallation(
      Edited("transition_length = 0.30      # m, the grip jaw length (assumed, as ramp_length)\nswitch = \"momentum\"",
             "switch = \"paper\""),
      kReference);
  EXPECT_EQ(paper.bull_wheel.entry_transition_length_m, 0.0);
  EXPECT_EQ(paper.bull_wheel.entry_switch, BullWheelParameters::Switch::kPaper);
}

TEST(InstallationErrors, EntryExitAndInitialStateKeys) {
  EXPECT_THAT(ErrorOf(Edited("transition_length = 0.30", "transition_length = -0.1")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("bull_wheel.entry.transition_length"),
                    HasSubstr("-0.1"), HasSubstr(">= 0")));
  EXPECT_THAT(ErrorOf(Edited("transition_length = 0.30", "transition_length = 9.0")),
              AllOf(HasSubstr("bull_wheel.entry.transition_length"), HasSubstr("at most the arc")));
  EXPECT_THAT(ErrorOf(Edited("switch = \"momentum\"", "switch = \"impulse\"")),
              AllOf(HasSubstr("bull_wheel.entry.switch"), HasSubstr("impulse"), HasSubstr("\"momentum\" or \"paper\"")));
  EXPECT_THAT(ErrorOf(Edited("switch = \"momentum\"", "switch = \"paper\"")),
              AllOf(HasSubstr("bull_wheel.entry.transition_length"), HasSubstr("0.3"), HasSubstr("paper")));
  EXPECT_THAT(ErrorOf(Edited("initial_state = \"entry\"", "initial_state = \"rest\"")),
              AllOf(HasSubstr("simulation.initial_state"), HasSubstr("rest"), HasSubstr("\"entry\" or \"start\"")));
  EXPECT_THAT(ErrorOf(Edited("entry_swing_phases = 0", "entry_swing_phases = -1")),
              AllOf(HasSubstr("simulation.entry_swing_phases"), HasSubstr("-1"), HasSubstr("0..360")));
  EXPECT_THAT(ErrorOf(Edited("entry_swing_phases = 0", "entry_swing_phases = 361")),
              AllOf(HasSubstr("simulation.entry_swing_phases"), HasSubstr("361"), HasSubstr("0..360")));
  EXPECT_THAT(ErrorOf(Edited("entry_swing_phases = 0", "entry_swing_phases = 2.5")),
              AllOf(HasSubstr("simulation.entry_swing_phases"), HasSubstr("expected an integer")));
}

// Issue 14: the rings are placed on the wheel; the contact angles are derived.
TEST(InstallationErrors, RingPlacementKeys) {
  EXPECT_THAT(ErrorOf(Edited("lever = 0.18 ", "contact_angle_deg = -11.0\nlever = 0.18 ")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.contact_angle_deg"),
                    HasSubstr("no longer an input (value -11)"), HasSubstr("insert_radius, insert_height"),
                    HasSubstr("simchair check")));
  EXPECT_THAT(ErrorOf(Edited("contact_height = -0.90", "contact_angle_deg = 9\ncontact_height = -0.90")),
              AllOf(HasSubstr("guide_ring.contact_angle_deg"), HasSubstr("guide_ring.steel.radius")));
  EXPECT_THAT(ErrorOf(Edited("insert_normal_deg = 30.944", "insert_normal_deg = 135")),
              AllOf(HasSubstr("hold_down_ring.insert_normal_deg"), HasSubstr("got 135"), HasSubstr("[-90, 90]")));
  EXPECT_THAT(ErrorOf(Edited("lead_in_angle_deg = 5.0", "lead_in_angle_deg = -5")),
              AllOf(HasSubstr("hold_down_ring.lead_in_angle_deg"), HasSubstr("got -5"), HasSubstr(">= 0")));
  EXPECT_THAT(ErrorOf(Edited("lead_in_angle_deg = 5.0", "lead_in_angle_deg = 100")),
              AllOf(HasSubstr("hold_down_ring.lead_in_angle_deg"), HasSubstr("got 100 deg"), HasSubstr("90 deg")));
  EXPECT_THAT(ErrorOf(Edited("height = -0.904563", "")),
              AllOf(HasSubstr("guide_ring.steel.height"), HasSubstr("missing key")));
  // An insert the head presses with the chair hanging straight, or never reaches: named, with the depth.
  EXPECT_THAT(ErrorOf(Edited("insert_radius = 2.498556", "insert_radius = 2.45")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.insert_radius"),
                    HasSubstr("pressed already at phi = 0")));
  EXPECT_THAT(ErrorOf(Edited("insert_radius = 2.498556", "insert_radius = 3.5")),
              AllOf(HasSubstr("hold_down_ring.insert_radius"), HasSubstr("does not reach the ring")));
  // The lead-in is optional (default 0).
  const Installation no_key = ParseInstallation(Edited("lead_in_angle_deg = 5.0", ""), kReference);
  EXPECT_EQ(no_key.hold_down_ring.lead_in_angle_rad, 0.0);
}

TEST(InstallationErrors, MissingKey) {
  EXPECT_THAT(ErrorOf(Edited("rope_radius = 2.40", "")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("bull_wheel.rope_radius"), HasSubstr("missing key")));
}

TEST(InstallationErrors, WrongType) {
  EXPECT_THAT(ErrorOf(Edited("tension = 180.0e3", "tension = \"high\"")),
              AllOf(HasSubstr("rope.tension"), HasSubstr("the string \"high\""), HasSubstr("expected a number")));
}

TEST(InstallationErrors, NegativeMass) {
  EXPECT_THAT(ErrorOf(Edited("mass = 14.0", "mass = -14.0")),
              AllOf(HasSubstr("grip.mass"), HasSubstr("-14"), HasSubstr("expected a positive number")));
}

TEST(InstallationErrors, NonPositiveRadius) {
  EXPECT_THAT(ErrorOf(Edited("radius = 2.242328", "radius = 0.0")),
              AllOf(HasSubstr("guide_ring.steel.radius"), HasSubstr("got 0"), HasSubstr("positive")));
}

TEST(InstallationErrors, SeatThatDoesNotExist) {
  EXPECT_THAT(ErrorOf(Edited("{ mass = 80.0, seat = 2 }", "{ mass = 80.0, seat = 7 }")),
              AllOf(HasSubstr("load_cases[4].payload[0].seat"), HasSubstr("got 7"), HasSubstr("0..3")));
}

TEST(InstallationErrors, NonPositiveDefiniteInertia) {
  EXPECT_THAT(ErrorOf(Edited("inertia = [40.0, 58.0, 52.0]", "inertia = [40.0, -58.0, 52.0]")),
              AllOf(HasSubstr("hanger_chair.inertia"), HasSubstr("-58"), HasSubstr("principal moments")));
  // Positive but impossible for any rigid body (triangle inequality).
  EXPECT_THAT(ErrorOf(Edited("inertia = [40.0, 58.0, 52.0]", "inertia = [1.0, 1.0, 52.0]")),
              HasSubstr("hanger_chair.inertia"));
}

TEST(InstallationErrors, SyntaxErrorReportsLineAndColumn) {
  const std::string text = Edited("feet = 12", "feet = = 12");
  // The line of "feet" in the reference file.
  int line = 1;
  for (std::size_t i = 0; i < text.find("feet = = 12"); ++i) line += text[i] == '\n';
  const std::string error = ErrorOf(text);
  EXPECT_THAT(error, AllOf(HasSubstr("TOML syntax error"), HasSubstr("saloberkopf-like.toml:" + std::to_string(line) + ":")));
}

TEST(InstallationErrors, TotalMassMustMatchParts) {
  EXPECT_THAT(ErrorOf(Edited("total_mass = 483.13", "total_mass = 480.00")),
              AllOf(HasSubstr("load_cases[5].total_mass"), HasSubstr("load case 6"), HasSubstr("480"),
                    HasSubstr("483.13")));
}

TEST(InstallationErrors, UnknownRubberAndModel) {
  EXPECT_THAT(ErrorOf(Edited("rubber = \"hold_down_rubber\"", "rubber = \"soft\"")),
              AllOf(HasSubstr("hold_down_ring.rubber"), HasSubstr("\"soft\""), HasSubstr("guide_ring_rubber")));
  EXPECT_THAT(ErrorOf(Edited("model = \"neo-hookean\"", "model = \"ogden\"")),
              AllOf(HasSubstr("rubbers.guide_ring_rubber.model"), HasSubstr("ogden")));
}

TEST(Installation, CushionContactLengthDefaultsToTheArmDiameter) {
  const Installation inst = LoadInstallation(kReference);
  EXPECT_DOUBLE_EQ(inst.guide_ring.cushion_contact_length_m, 2.0 * 0.0445);  // arm_radius = 0.0445 m
  const Installation longer = ParseInstallation(
      Edited("thickness = 0.020 ", "thickness = 0.020\ncontact_length = 0.12 #"), kReference);
  EXPECT_DOUBLE_EQ(longer.guide_ring.cushion_contact_length_m, 0.12);
  EXPECT_DOUBLE_EQ(longer.guide_ring.cushion_thickness_m, 0.020);
}

TEST(InstallationErrors, NonPositiveCushionContactLength) {
  EXPECT_THAT(ErrorOf(Edited("thickness = 0.020 ", "thickness = 0.020\ncontact_length = -0.05 #")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("guide_ring.cushion.contact_length"),
                    HasSubstr("-0.05"), HasSubstr("expected a positive length")));
  EXPECT_THAT(ErrorOf(Edited("thickness = 0.020 ", "thickness = 0.020\ncontact_length = 0 #")),
              AllOf(HasSubstr("guide_ring.cushion.contact_length"), HasSubstr("got 0")));
}

// The bad rubber inputs of issue 4 that the parser itself rejects (a
// self-intersecting profile and an indenter inside the rubber need the
// geometry: tests/stages/rubber_stage_test.cpp).
TEST(InstallationErrors, ZeroRubberThickness) {
  EXPECT_THAT(ErrorOf(Edited("thickness = 0.020 ", "thickness = 0.0 ")),
              AllOf(HasSubstr("guide_ring.cushion.thickness"), HasSubstr("got 0"), HasSubstr("positive")));
  EXPECT_THAT(ErrorOf(Edited("insert_thickness = ", "insert_thickness = 0.0 #")),
              AllOf(HasSubstr("hold_down_ring.insert_thickness"), HasSubstr("got 0"), HasSubstr("positive")));
}

TEST(InstallationErrors, NegativeRubberModulus) {
  EXPECT_THAT(ErrorOf(Edited("c10 = 0.55e6", "c10 = -0.55e6")),
              AllOf(HasSubstr("rubbers.hold_down_rubber.c10"), HasSubstr("-550000"), HasSubstr("positive")));
  EXPECT_THAT(ErrorOf(Edited("bulk_modulus = ", "bulk_modulus = -1.0e9 #")),
              AllOf(HasSubstr("rubbers.hold_down_rubber.bulk_modulus"), HasSubstr("-1000000000"),
                    HasSubstr("positive")));
}

TEST(InstallationErrors, MissingPulltestFileIsNamed) {
  EXPECT_THAT(ErrorOf(Edited("pulltest/liner-pulltest.csv", "pulltest/none.csv")),
              AllOf(HasSubstr("liner.pulltest"), HasSubstr("none.csv"), HasSubstr("relative to the installation")));
}

TEST(InstallationErrors, LoadCaseLookupNamesTheIds) {
  const Installation inst = LoadInstallation(kReference);
  try {
    inst.FindLoadCase(9);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), AllOf(HasSubstr("9"), HasSubstr("1, 2, 3, 4, 5, 6")));
  }
}

}  // namespace
}  // namespace simchair::installation_test

namespace simchair::installation_issue27_test {
namespace {

const std::filesystem::path kFile =
    std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";

std::string Text() {
  std::ifstream in(kFile);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string With(std::string text, const std::string& after, const std::string& line) {
  const auto at = text.find(after);
  EXPECT_NE(at, std::string::npos) << after;
  return text.insert(at + after.size(), line);
}

// Issue 27's keys: a rubber's loss factor (not read by the rubber FE: its
// section's hash text without it is the text of a file that does not give it),
// the guide ring's lead-in, and their bounds.
TEST(InstallationIssue27, LossFactorAndGuideRingLeadInAreReadAndBounded) {
  // Remove the reference's own values first, so that "absent" is the baseline.
  std::string base = Text();
  for (const char* key : {"loss_factor = ", "lead_in_angle_deg = "}) {
    for (std::size_t at = base.find(std::string("\n") + key); at != std::string::npos;
         at = base.find(std::string("\n") + key))
      base.erase(at + 1, base.find('\n', at + 1) - at);
  }
  const Installation plain = ParseInstallation(base, kFile);
  EXPECT_EQ(plain.hold_down_ring.rubber.loss_factor, 0.0);
  EXPECT_EQ(plain.guide_ring.lead_in_angle_rad, 0.0);
  const std::string damped_text = With(base, "[rubbers.hold_down_rubber]\n", "loss_factor = 0.12\n");
  const Installation damped = ParseInstallation(damped_text, kFile);
  EXPECT_DOUBLE_EQ(damped.hold_down_ring.rubber.loss_factor, 0.12);
  EXPECT_EQ(damped.CanonicalSectionExcept("rubbers.hold_down_rubber", {"loss_factor"}),
            plain.CanonicalSection("rubbers.hold_down_rubber"));
  EXPECT_NE(damped.CanonicalSection("rubbers.hold_down_rubber"), plain.CanonicalSection("rubbers.hold_down_rubber"));
  EXPECT_EQ(plain.CanonicalSectionExcept("rubbers.hold_down_rubber", {"loss_factor"}),
            plain.CanonicalSection("rubbers.hold_down_rubber"));
  const Installation led = ParseInstallation(With(base, "[guide_ring]\n", "lead_in_angle_deg = 12.5\n"), kFile);
  EXPECT_NEAR(led.guide_ring.lead_in_angle_rad, 12.5 * M_PI / 180.0, 1e-15);
  for (const auto& [after, line, key] :
       {std::tuple<std::string, std::string, std::string>{"[rubbers.guide_ring_rubber]\n", "loss_factor = 1.5\n",
                                                          "rubbers.guide_ring_rubber.loss_factor"},
        {"[rubbers.guide_ring_rubber]\n", "loss_factor = -0.1\n", "rubbers.guide_ring_rubber.loss_factor"},
        {"[guide_ring]\n", "lead_in_angle_deg = 120.0\n", "guide_ring.lead_in_angle_deg"}}) {
    try {
      ParseInstallation(With(base, after, line), kFile);
      ADD_FAILURE() << "expected an InputError for " << line;
    } catch (const InputError& e) {
      EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr(key)) << e.what();
    }
  }
}

}  // namespace
}  // namespace simchair::installation_issue27_test
