// simchair's passage against the Simbody peer (peers/simbody_carrier_model.h,
// issue 19): load cases 1, 5, 6 at 2.6 m/s, rings off and on, on the
// reference installation and the tables the pipeline makes for it
// (tests/dynamics/reference_tables/), in each of the three entry/exit models
// of issue 13: the finite transition of the reference (K0 along the chord over
// 0.30 m, the main case), and the sudden switch keeping the momenta or, as the
// paper, the rates continuous. Over the whole passage, on a common 5 ms
// grid: phi, beta, chi within 1e-4 rad, and C, M_C, A (body-1 axes, Eqs. 5-6)
// within 0.5 % of each one's peak magnitude (the norm of the difference
// vector against the peak of the vector's norm). And a peer with a wrong
// body-2 inertia must disagree clearly: the comparison can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/ring_placement.h"
#include "stages/simulate_stage.h"
#include "peers/simbody_carrier_model.h"

namespace simchair::peers {
namespace {

constexpr double kSpeed_m_per_s = 2.6;
constexpr double kOutputInterval_s = 5e-3;
// The acceptance bounds: what an engineer reading the loads needs.
constexpr double kAngleTolerance_rad = 1e-4;
constexpr double kLoadTolerance = 5e-3;  // of each quantity's peak
// Both programs integrate the same model to ~1e-8 (simchair rtol 1e-8,
// Simbody accuracy 1e-9): measured <= 4e-8 rad and <= 6e-7 of the peaks, and
// the differences fall to ~1e-10 when both tolerances are tightened to 1e-11
// (docs/dynamics.md). So anything above these tighter bounds is a modelling
// difference, not integration error: they guard the agreement itself.
constexpr double kModelAngleTolerance_rad = 1e-6;
constexpr double kModelLoadTolerance = 1e-5;

std::filesystem::path SourceDir() { return std::filesystem::path(SIMCHAIR_SOURCE_DIR); }

PassageTables ReferenceTables() {
  const std::filesystem::path dir = SourceDir() / "tests/dynamics/reference_tables";
  SimulateOptions o;
  o.liner_table = dir / "liner_moment.csv";
  o.hold_down_table = dir / "hold_down_ring.csv";
  o.guide_ring_table = dir / "guide_ring_effective_offsets.csv";
  return ReadPassageTables(o);
}

// issue 13's entry/exit models.
enum class EntryModel { kTransition, kMomentum, kPaper };
const char* EntryModelName(EntryModel m) {
  return m == EntryModel::kTransition ? "transition" : m == EntryModel::kMomentum ? "momentum" : "paper";
}

struct Agreement {
  double phi = 0, beta = 0, chi = 0;  // max abs difference, rad
  double C = 0, MC = 0, A = 0;        // max |difference| / max |simchair's|
  double MA = 0;                      // M_A too (Eq. 7), beyond the list
  double peak_C = 0, peak_MC = 0, peak_A = 0, peak_MA = 0;
  size_t samples = 0;
  double simchair_s = 0, simbody_s = 0;
  long simbody_steps = 0;
  size_t contacts = 0;  // ring contact intervals (simchair's located events)
};

class SimbodyPeer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    installation_ = new Installation(LoadInstallation(SourceDir() / "data/reference/saloberkopf-like.toml"));
    // The peer's force element is the elastic ring law with the hold-down
    // lead-in; the rubbers' Hunt-Crossley damping has its own Simbody peer
    // (hunt_crossley_simbody_peer_test.cpp, HuntCrossleyForce itself), and
    // the guide ring's lead-in is the hold-down one's function on its radius
    // (ring_lead_in_test.cpp). Issue 27 gave the reference both.
    installation_->hold_down_ring.rubber.loss_factor = 0.0;
    installation_->guide_ring.rubber.loss_factor = 0.0;
    installation_->guide_ring.lead_in_angle_rad = 0.0;
    tables_ = new PassageTables(ReferenceTables());
  }
  static void TearDownTestSuite() {
    delete installation_;
    delete tables_;
  }

  // Both programs on one load case; `perturb` changes the peer's model only.
  // `edit` changes the installation of both (ring placement, lead-in).
  static Agreement Compare(int load_case, bool rings, EntryModel entry, void (*perturb)(CarrierModel*) = nullptr,
                           void (*edit)(Installation*) = nullptr) {
    Installation installation = *installation_;
    if (edit) edit(&installation);
    BullWheelParameters& wheel = installation.bull_wheel;
    BullWheelParameters::Switch sudden = BullWheelParameters::Switch::kMomentum;
    if (entry != EntryModel::kTransition) {
      wheel.entry_transition_length_m = 0.0;
      wheel.entry_switch =
          entry == EntryModel::kPaper ? BullWheelParameters::Switch::kPaper : BullWheelParameters::Switch::kMomentum;
      sudden = wheel.entry_switch;
    }
    SimulateOptions o;
    o.load_case_id = load_case;
    o.speed_m_per_s = kSpeed_m_per_s;
    o.output_interval_s = kOutputInterval_s;
    o.hold_down_ring_on = o.guide_ring_on = rings;
    PassageTables tables = *tables_;
    if (!rings) tables.hold_down.reset(), tables.guide_ring.reset();
    const PassageSimulation ours = SimulatePassage(installation, o, tables);

    CarrierModel model = BuildCarrierModel(installation, installation.FindLoadCase(load_case), o, tables);
    if (perturb) perturb(&model);
    const RopePathParameters path{PathParametersFrom(installation.bull_wheel, kSpeed_m_per_s), wheel.entry_transition_length_m,
                                  sudden};
    SimbodyPassageSettings settings;
    settings.output_interval_s = kOutputInterval_s;
    // The peer starts where simchair's passage starts (its first sample, t = 0;
    // with initial_state = "entry" simchair computed it backwards from the
    // chair's arrival at the wheel).
    const PassageSample& start = ours.result.samples.front();
    EXPECT_EQ(start.t_s, 0.0);
    const SimbodyPassage peer = SimulatePassageWithSimbody(model, path, start.q, start.q_dot, settings);

    const std::vector<PassageSample>& a = ours.result.samples;
    const std::vector<SimbodyPassageSample>& b = peer.samples;
    // simchair also writes the final instant when the grid does not end on it.
    EXPECT_TRUE(a.size() == b.size() || a.size() == b.size() + 1) << a.size() << " " << b.size();
    Agreement g;
    g.samples = std::min(a.size(), b.size());
    double dC = 0, dMC = 0, dA = 0, dMA = 0;
    for (size_t i = 0; i < g.samples; ++i) {
      EXPECT_NEAR(a[i].t_s, b[i].t_s, 1e-9);
      const Eigen::Vector3d dq = (a[i].q - b[i].q).cwiseAbs();
      g.phi = std::max(g.phi, dq(0));
      g.beta = std::max(g.beta, dq(1));
      g.chi = std::max(g.chi, dq(2));
      dC = std::max(dC, (a[i].joint.C_1 - b[i].C_1).norm());
      dMC = std::max(dMC, (a[i].joint.MC_1 - b[i].MC_1).norm());
      dA = std::max(dA, (a[i].joint.A_1 - b[i].A_1).norm());
      dMA = std::max(dMA, (a[i].joint.MA_1 - b[i].MA_1).norm());
      g.peak_C = std::max(g.peak_C, a[i].joint.C_1.norm());
      g.peak_MC = std::max(g.peak_MC, a[i].joint.MC_1.norm());
      g.peak_A = std::max(g.peak_A, a[i].joint.A_1.norm());
      g.peak_MA = std::max(g.peak_MA, a[i].joint.MA_1.norm());
    }
    g.C = dC / g.peak_C;
    g.MC = dMC / g.peak_MC;
    g.A = dA / g.peak_A;
    g.MA = dMA / g.peak_MA;
    g.simchair_s = ours.summary.compute_time_s;
    g.simbody_s = peer.compute_time_s;
    g.simbody_steps = peer.steps;
    g.contacts = ours.summary.contacts.size();
    std::printf(
        "%-10s LC%d rings %-3s%s | max|d phi| %.2e  max|d beta| %.2e  max|d chi| %.2e rad | "
        "max|d C| %.2e (peak %.0f N)  max|d M_C| %.2e (peak %.0f N m)  max|d A| %.2e (peak %.0f N)  "
        "max|d M_A| %.2e (peak %.0f N m) | "
        "%zu samples, %zu ring contacts | simchair %.2f s, Simbody %.2f s (%ld steps)\n",
        EntryModelName(entry), load_case, rings ? "on" : "off", perturb ? " (peer's inertia perturbed)" : "", g.phi,
        g.beta, g.chi, g.C, g.peak_C, g.MC, g.peak_MC, g.A, g.peak_A, g.MA, g.peak_MA, g.samples, g.contacts,
        g.simchair_s, g.simbody_s, g.simbody_steps);
    return g;
  }

  static void ExpectAgreement(const Agreement& g) {
    EXPECT_GT(g.samples, 1000u);
    EXPECT_LT(g.phi, kAngleTolerance_rad);
    EXPECT_LT(g.beta, kAngleTolerance_rad);
    EXPECT_LT(g.chi, kAngleTolerance_rad);
    EXPECT_LT(g.C, kLoadTolerance);
    EXPECT_LT(g.MC, kLoadTolerance);
    EXPECT_LT(g.A, kLoadTolerance);
    EXPECT_LT(std::max({g.phi, g.beta, g.chi}), kModelAngleTolerance_rad);
    EXPECT_LT(g.MA, kLoadTolerance);
    EXPECT_LT(std::max({g.C, g.MC, g.A, g.MA}), kModelLoadTolerance);
  }

  static Installation* installation_;
  static PassageTables* tables_;
};
Installation* SimbodyPeer::installation_ = nullptr;
PassageTables* SimbodyPeer::tables_ = nullptr;

struct PeerCase {
  EntryModel entry;
  int load_case;
  bool rings;
};

class SimbodyPeerCase : public SimbodyPeer, public ::testing::WithParamInterface<PeerCase> {};

TEST_P(SimbodyPeerCase, AgreesOverTheWholePassage) {
  const PeerCase& c = GetParam();
  ExpectAgreement(Compare(c.load_case, c.rings, c.entry));
}

std::vector<PeerCase> AllCases() {
  std::vector<PeerCase> cases;
  for (EntryModel entry : {EntryModel::kTransition, EntryModel::kMomentum, EntryModel::kPaper})
    for (int load_case : {1, 5, 6})
      for (bool rings : {false, true}) cases.push_back({entry, load_case, rings});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(LoadCases, SimbodyPeerCase, ::testing::ValuesIn(AllCases()),
                         [](const ::testing::TestParamInfo<PeerCase>& info) {
                           return std::string(EntryModelName(info.param.entry)) + "_LC" +
                                  std::to_string(info.param.load_case) +
                                  (info.param.rings ? "_rings_on" : "_rings_off");
                         });

TEST_F(SimbodyPeer, TheReferenceHasTheFiniteTransition) {
  // The main case above is the reference's own entry model.
  EXPECT_DOUBLE_EQ(installation_->bull_wheel.entry_transition_length_m, 0.30);
}

// The rings fixed to the wheel where they move relative to A (issue 14): LC5
// with the insert placed for -5 deg (pressed from the entry instant) and a
// 10 deg lead-in (the insert still rising along its normal when the head
// meets it, 0.10 s after entry; the lead-in ends at 0.16 s), so the peer's own
// wheel-axis geometry and lead-in ramp (written in W) are compared with
// simchair's during a contact with a moving insert.
TEST_F(SimbodyPeer, AgreesWithTheInsertMeetingTheHeadWhileItRises) {
  const Agreement g = Compare(5, true, EntryModel::kTransition, nullptr, [](Installation* inst) {
    PlaceHoldDownInsertAt(inst, -5.0 * M_PI / 180.0);
    inst->hold_down_ring.lead_in_angle_rad = 10.0 * M_PI / 180.0;
  });
  EXPECT_GT(g.contacts, 0u);
  ExpectAgreement(g);
}

// The comparison can fail: body 2's moment of inertia about the pin axis x1
// 25 % too large in the peer only (a plausible input slip) must show up
// outside the acceptance bounds. (10 % did before issue 14 revised the
// reference's swing damping, 150 -> 1500 N m s/rad: then chi 8.6e-3 rad, 86
// times the bound, M_C 1.2 % of its peak; with the damping, M_C 0.38 % and C
// 0.38 %, inside the 0.5 % bound; chi still 5.9e-3 rad.)
TEST_F(SimbodyPeer, AWrongInertiaInThePeerIsAClearDisagreement) {
  const Agreement g = Compare(6, true, EntryModel::kTransition, [](CarrierModel* m) { m->mass.I_G2_2(0, 0) *= 1.25; });
  EXPECT_GT(g.chi, 10.0 * kAngleTolerance_rad);
  EXPECT_GT(g.MC, kLoadTolerance);
  EXPECT_GT(g.C, kLoadTolerance);
}

// Issue 13 in the peer alone (no simchair code involved): K0's heading
// along the chord over a transition length L (peers/k0_prescribed_motion.h)
// converges, as L -> 0, to the sudden switch that keeps the generalized
// momenta continuous (M_ff du_f = -M_fp du_p in Simbody's mass matrix), not to
// the paper's switch that keeps the relative rates. LC6, no rings, 2.6 m/s.
// Measured: max |dq| to the momentum switch 4.2e-3 rad at L = 0.1 m, 9.4e-5 at
// 0.01 m; the paper's switch is 0.17 rad away; peak |beta| 10.2 deg with the
// momentum switch against 0.87 deg with the paper's.
TEST_F(SimbodyPeer, FiniteTransitionConvergesToTheMomentumSwitch) {
  SimulateOptions o;
  o.load_case_id = 6;
  o.speed_m_per_s = kSpeed_m_per_s;
  o.hold_down_ring_on = o.guide_ring_on = false;
  PassageTables tables = *tables_;
  tables.hold_down.reset(), tables.guide_ring.reset();
  const LoadCase& lc = installation_->FindLoadCase(6);
  const CarrierModel model = BuildCarrierModel(*installation_, lc, o, tables);
  const Eigen::Vector3d q0(lc.phi0_rad, 0.0, StaticChi_rad(model.geometry, lc.phi0_rad, 0.0));
  auto run = [&](double L, BullWheelParameters::Switch sudden) {
    const RopePathParameters path{PathParametersFrom(installation_->bull_wheel, kSpeed_m_per_s), L, sudden};
    return SimulatePassageWithSimbody(model, path, q0, Eigen::Vector3d::Zero(), SimbodyPassageSettings{});
  };
  auto max_dq = [](const SimbodyPassage& a, const SimbodyPassage& b) {
    double d = 0.0;
    for (size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
      d = std::max(d, (a.samples[i].q - b.samples[i].q).cwiseAbs().maxCoeff());
    return d;
  };
  auto peak_beta_deg = [](const SimbodyPassage& p) {
    double b = 0.0;
    for (const SimbodyPassageSample& s : p.samples) b = std::max(b, std::abs(s.q(1)));
    return b * 180.0 / M_PI;
  };
  const SimbodyPassage momentum = run(0.0, BullWheelParameters::Switch::kMomentum), paper = run(0.0, BullWheelParameters::Switch::kPaper);
  const double d_100mm = max_dq(run(0.1, BullWheelParameters::Switch::kMomentum), momentum);
  const double d_10mm = max_dq(run(0.01, BullWheelParameters::Switch::kMomentum), momentum);
  const double d_paper = max_dq(paper, momentum);
  std::printf(
      "LC6 no rings: max|dq| to the momentum switch: L = 0.1 m %.2e, L = 0.01 m %.2e rad; paper's switch %.2e "
      "rad; peak |beta| momentum %.2f deg, paper %.2f deg\n",
      d_100mm, d_10mm, d_paper, peak_beta_deg(momentum), peak_beta_deg(paper));
  EXPECT_LT(d_10mm, 0.1 * d_100mm);  // at least first order in L
  EXPECT_LT(d_10mm, 1e-3);
  EXPECT_GT(d_paper, 100.0 * d_10mm);
  EXPECT_GT(peak_beta_deg(momentum), 5.0 * peak_beta_deg(paper));
}

}  // namespace
}  // namespace simchair::peers
