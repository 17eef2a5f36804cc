// Input checks of the rubber stage (stages/rubber_stage.h): bad geometry and
// material are clear InputErrors naming the key (the bad-input list of issue
// 4: a self-intersecting profile, a zero thickness, a negative modulus, an
// indenter that starts inside the rubber, also through `simchair rubber`);
// the tube radius is read from the ring section; a small frictionless insert
// curve rises monotonically; the cushion force scales with
// guide_ring.cushion.contact_length.
#include "stages/rubber_stage.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/installation.h"
#include "core/parameter_checks.h"
#include "tests/fe/reference_hold_down_insert.h"

namespace simchair::rubber_stage_test {
namespace {

HoldDownRingParameters Insert() { return testing::CoarseReferenceInsert(); }

void ExpectInputError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    FAIL() << "expected InputError mentioning " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// Whether the (partial) parameters have the problem `message` at `key`
// among others (core/parameter_checks.h).
template <typename T>
bool HasProblem(const T& parameters, const std::string& key, const std::string& message) {
  const std::vector<ParameterProblem> problems = Problems(parameters);
  return std::any_of(problems.begin(), problems.end(),
                     [&](const ParameterProblem& p) { return p.key == key && p.message == message; });
}

TEST(RubberStage, TubeRadiusFromTheRingSection) {
  EXPECT_DOUBLE_EQ(TubeOuterRadius_m("CHS 114.3x5"), 0.05715);
  ExpectInputError([] { TubeOuterRadius_m("RHS 120x80x6"); }, "CHS");
}

TEST(RubberStage, BadInsertInputsAreInputErrors) {
  // The parameters' own checks are core's (core/parameter_checks.h), which
  // the reader and any front end call; the setup checks what needs the model.
  auto p = Insert();
  p.insert_thickness_m = 0.0;
  p.model.max_depth_fraction = 1.5;
  EXPECT_TRUE(HasProblem(p, "insert_thickness", "got 0, expected a positive number"));
  EXPECT_TRUE(HasProblem(p, "model.max_depth_fraction",
                         "got 1.5, expected a fraction of the rubber thickness below 0.9"));
  ExpectInputError([] { auto p = Insert(); p.rubber.c10_Pa = -1e5; HoldDownInsertSetup(p); }, "rubbers.hold_down_rubber.c10");
  ExpectInputError([] { auto p = Insert(); p.rubber.bulk_modulus_Pa = -1.0; HoldDownInsertSetup(p); }, "bulk_modulus");
  ExpectInputError(
      [] {
        auto p = Insert();
        p.model.profile_m = {{0, 0}, {0.03, 0.02}, {0.03, 0}, {0, 0.02}};  // bow tie
        HoldDownInsertSetup(p);
      },
      "self-intersecting");
}

TEST(RubberStage, BadCushionInputsAreInputErrors) {
  GuideRingParameters gr;
  gr.arm_radius_m = 0.0445;
  gr.cushion_thickness_m = 0.0;
  gr.steel.ring_section = "CHS 114.3x5";
  gr.rubber = RubberMaterial{"guide_ring_rubber", RubberMaterial::Model::kNeoHookean, 0.4e6, 0.0, 0.8e9};
  gr.model = Insert().model;
  EXPECT_TRUE(HasProblem(gr, "cushion.thickness", "got 0, expected a positive number"));
  gr.cushion_thickness_m = 0.02;
  ExpectInputError([&] { GuideRingCushionSetup(gr, 0.5); }, "approach_offsets");
}

GuideRingParameters Cushion() {
  GuideRingParameters gr;
  gr.arm_radius_m = 0.0445;
  gr.cushion_thickness_m = 0.02;
  gr.cushion_contact_length_m = 2.0 * gr.arm_radius_m;
  gr.friction = 0.0;
  gr.steel.ring_section = "CHS 114.3x5";
  gr.rubber = RubberMaterial{"guide_ring_rubber", RubberMaterial::Model::kNeoHookean, 0.4e6, 0.0, 0.8e9};
  gr.model.element_size_m = 0.02 / 2.0;
  gr.model.contact_element_size_m = 0.02 / 4.0;
  gr.model.max_depth_fraction = 0.1;
  gr.model.depth_increments = 2;
  return gr;
}

TEST(RubberStage, SelfIntersectingProfilesNameTheirKey) {
  ExpectInputError(
      [] {
        auto p = Insert();
        p.model.profile_m = {{0, 0}, {0.03, 0.02}, {0.03, 0}, {0, 0.02}};  // bow tie
        HoldDownInsertSetup(p);
      },
      "hold_down_ring.model.profile");
  ExpectInputError(
      [] {
        auto gr = Cushion();
        gr.model.profile_m = {{0.06, -0.01}, {0.07, 0.01}, {0.07, -0.01}, {0.06, 0.01}};  // bow tie
        GuideRingCushionSetup(gr, 0.0);
      },
      "guide_ring.cushion.model.profile");
}

TEST(RubberStage, BadCushionMaterialNamesTheKeyAndValue) {
  auto gr = Cushion();
  gr.rubber.c10_Pa = -0.4e6;
  ExpectInputError([&] { GuideRingCushionSetup(gr, 0.0); }, "rubbers.guide_ring_rubber.c10 = -400000");
}

// A user cushion profile that bulges 5 mm beyond the nominal outer radius,
// where the arm starts (touching the nominal sleeve): the indenter starts
// inside the rubber, an InputError before anything is solved.
TEST(RubberStage, IndenterStartingInsideTheCushionIsAnInputError) {
  auto gr = Cushion();
  const double ri = TubeOuterRadius_m(gr.steel.ring_section);
  const double ro = ri + gr.cushion_thickness_m;
  std::vector<Eigen::Vector2d> profile;
  for (int deg = -60; deg <= 60; deg += 10) {
    const double t = deg * std::numbers::pi / 180.0;
    profile.emplace_back((ro + 0.005) * std::cos(t), (ro + 0.005) * std::sin(t));
  }
  for (int deg = 60; deg >= -60; deg -= 10) {
    const double t = deg * std::numbers::pi / 180.0;
    profile.emplace_back(ri * std::cos(t), ri * std::sin(t));
  }
  gr.model.profile_m = profile;
  const IndentationSetup s = GuideRingCushionSetup(gr, 0.0);
  ExpectInputError([&] { RunIndentation(s, 2, Log(Log::Level::kQuiet)); }, "inside the rubber");
}

// The cushion force is the plane-strain force per metre times the contact
// length: doubling guide_ring.cushion.contact_length doubles F_h, F_v and
// F_res at every depth of the same (coarse) model.
TEST(RubberStage, CushionForceScalesWithTheContactLength) {
  GuideRingParameters gr = Cushion();
  const IndentationSetup one = GuideRingCushionSetup(gr, 0.01);
  EXPECT_DOUBLE_EQ(one.effective_length_m, 0.089);
  gr.cushion_contact_length_m = 2.0 * 0.089;
  const IndentationSetup two = GuideRingCushionSetup(gr, 0.01);
  EXPECT_DOUBLE_EQ(two.effective_length_m, 0.178);
  const IndentationCurve a = RunIndentation(one, 2, Log(Log::Level::kQuiet));
  const IndentationCurve b = RunIndentation(two, 2, Log(Log::Level::kQuiet));
  ASSERT_GE(a.depth_m.size(), 3u);
  ASSERT_EQ(b.depth_m.size(), a.depth_m.size());  // the steps follow the curve's shape, not its scale
  for (size_t i = 1; i < a.depth_m.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.depth_m[i], a.depth_m[i]);
    const double f_res = a.force_N[i].norm();
    EXPECT_GT(f_res, 0.0);
    EXPECT_NEAR(b.force_N[i].norm(), 2.0 * f_res, 1e-9 * f_res) << "depth " << a.depth_m[i];
    EXPECT_NEAR(b.force_N[i].x(), 2.0 * a.force_N[i].x(), 1e-9 * f_res);
    EXPECT_NEAR(b.force_N[i].y(), 2.0 * a.force_N[i].y(), 1e-9 * f_res);
  }
}

// The bad-input list through the command: each an input error (exit 2) whose
// message names the key and the value, with no curve written.
TEST(RubberCommand, BadInputsAreInputErrorsNamingTheKey) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("simchair_rubber_stage_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path reference = fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";
  fs::copy(reference.parent_path() / "pulltest", dir / "pulltest", fs::copy_options::recursive);
  std::string text;
  {
    std::ifstream in(reference);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  struct Case {
    std::string name, toml;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {"self_intersecting",
       edited("max_depth_fraction = 0.85", "max_depth_fraction = 0.85\nprofile = [[0.0, 0.0], [0.03, 0.02], [0.03, 0.0], [0.0, 0.02]]"),
       {"hold_down_ring.model.profile", "self-intersecting"}},
      {"zero_thickness", edited("thickness = 0.020 ", "thickness = 0.0 "), {"guide_ring.cushion.thickness", "got 0"}},
      {"negative_modulus", edited("c10 = 0.40e6", "c10 = -0.40e6"), {"rubbers.guide_ring_rubber.c10", "-400000"}},
      // Found by the stage, not the loader: still named with the file.
      {"rectangular_ring", edited("ring_section = \"CHS 114.3x5\"", "ring_section = \"RHS 120x80x6\""),
       {"rectangular_ring.toml: ", "guide_ring.steel.ring_section", "\"RHS 120x80x6\" is not a circular tube"}},
  };
  const std::string binary = SIMCHAIR_BINARY;
  for (const Case& c : cases) {
    const fs::path file = dir / (c.name + ".toml");
    {
      std::ofstream out(file);
      out << c.toml;
    }
    const fs::path out_dir = dir / (c.name + "_out");
    const fs::path err = dir / (c.name + ".err");
    const int status = std::system((binary + " rubber " + file.string() + " --out " + out_dir.string() + " 2> " +
                                    err.string() + " > /dev/null").c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << c.name;
    std::ifstream in(err);
    std::stringstream message;
    message << in.rdbuf();
    for (const std::string& f : c.fragments)
      EXPECT_NE(message.str().find(f), std::string::npos) << c.name << ": " << message.str();
    EXPECT_FALSE(fs::exists(out_dir / "hold_down_insert.csv")) << c.name;
    EXPECT_FALSE(fs::exists(out_dir / "guide_ring_cushion.csv")) << c.name;
  }
  fs::remove_all(dir);
}

TEST(RubberStage, SmallInsertCurveRisesMonotonically) {
  const IndentationSetup s = HoldDownInsertSetup(Insert());
  const IndentationCurve c = RunIndentation(s, 4, Log(Log::Level::kQuiet));
  ASSERT_GE(c.depth_m.size(), 5u);  // at least the 4 requested increments, more where the curve bends
  EXPECT_NEAR(c.depth_m[1], 0.02 * 0.025, 1e-12);  // the first row at 2 % of the thickness
  EXPECT_NEAR(c.depth_m.back(), 0.2 * 0.025, 1e-12);
  for (size_t i = 1; i < c.depth_m.size(); ++i) {
    EXPECT_GT(c.force_N[i].y(), c.force_N[i - 1].y());
    EXPECT_GE(c.contact_width_m[i], c.contact_width_m[i - 1]);
  }
  EXPECT_LT(c.contact_width_m.back(), 0.06);
}

// A solver failure names the model, the increment and the depth reached
// (fixed increments, as the peers run them).
TEST(RubberStage, SolverFailureNamesTheModelAndDepth) {
  IndentationSetup s = HoldDownInsertSetup(Insert());
  s.stepping.adaptive = false;
  s.problem.newton.max_iterations = 1;  // cannot converge
  s.problem.min_step = 0.3;
  try {
    RunIndentation(s, 4, Log(Log::Level::kQuiet));
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hold_down_insert, increment 1/4 (depth 0 mm converged of 5 mm)"), std::string::npos) << m;
    EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
  }
}

// With automatic stepping the stop names the depth reached (also as a
// fraction of the thickness), the most distorted element and what to change.
TEST(RubberStage, AdaptiveStopNamesTheDepthTheElementAndWhatToChange) {
  IndentationSetup s = HoldDownInsertSetup(Insert());
  ASSERT_TRUE(s.stepping.adaptive);
  s.problem.newton.max_iterations = 1;  // cannot converge
  s.stepping.min_step = 0.01;
  try {
    RunIndentation(s, 4, Log(Log::Level::kQuiet));
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    for (const char* f : {"hold_down_insert: the rubber cannot be pressed deeper than 0 mm of the 5 mm asked for",
                          "(0 % of its thickness)", "did not converge", "The most distorted element",
                          "model.max_depth_fraction", "model.contact_element_size"})
      EXPECT_NE(m.find(f), std::string::npos) << f << " in: " << m;
  }
}

// The insert and the cushion offsets run on threads: the tables are the same
// byte for byte on one thread and on three.
TEST(RubberStage, ThreadsDoNotChangeTheTables) {
  Installation inst = LoadInstallation(std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/saloberkopf-like.toml");
  inst.hold_down_ring = Insert();
  inst.hold_down_ring.model.depth_increments = 2;
  inst.guide_ring.friction = 0.0;
  inst.guide_ring.approach_offsets_m = {-0.02, 0.0, 0.02};
  inst.guide_ring.model = Cushion().model;  // coarse: the test is about threads, not accuracy
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "rubber_stage_threads";
  std::filesystem::remove_all(dir);
  const Log quiet(Log::Level::kQuiet);
  RunRubberStage(inst, dir / "serial", quiet, 1);
  RunRubberStage(inst, dir / "threads", quiet, 3);
  auto text = [](const std::filesystem::path& f) {
    std::ifstream in(f);
    EXPECT_TRUE(in.good()) << f;
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  for (const char* f : {"hold_down_insert.csv", "guide_ring_cushion.csv"}) {
    const std::string serial = text(dir / "serial" / f);
    EXPECT_GT(serial.size(), 200u);
    EXPECT_EQ(serial, text(dir / "threads" / f)) << f;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace simchair::rubber_stage_test
