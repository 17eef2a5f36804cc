// LinerMomentFit: recovery of a known curve through Eq. (2) with noise and two
// gross outliers, band coverage, the bundled pull test, model choice and the
// failure modes.
#include "characteristics/liner_moment_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "characteristics/liner_moment_equation.h"
#include "characteristics/pulltest_data.h"
#include "core/error.h"
#include "tests/support/finite_difference.h"

namespace simchair::liner_moment_fit_test {
namespace {

using testing::CentralDifferenceGradient;
using testing::MatchesCentralDifferences;

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kSource = SIMCHAIR_SOURCE_DIR;

PullTestGeometry BundledGeometry() {
  return ReadPullTestGeometry(kSource + "/data/reference/pulltest/pulltest-geometry.toml");
}

std::vector<LinerMomentSample> SamplesOf(const PullTest& test, const PullTestGeometry& g) {
  std::vector<LinerMomentSample> samples;
  for (const PullTestPoint& p : test.points) {
    samples.push_back({p.phi_rad, p.rope_tension_N, LinerMomentFromPullTest(g, p), p.series, p.line});
  }
  return samples;
}

// The known curve: a righting moment, stiff near zero, saturating to a slope
// that grows with the rope tension (tau about 150 kN, the mean of the series).
double KnownMoment(double phi, double T) {
  const double tau = (T - 150e3) / 150e3;
  const double A = std::exp(6.3 + 0.9 * tau);
  const double b = std::exp(std::log(2.2 * kDeg) - 0.3 * tau);
  const double c = 2300.0 + 1500.0 * tau;
  return -(A * std::tanh(phi / b) + c * phi);
}

struct SyntheticPullTest {
  std::vector<LinerMomentSample> samples;
  std::vector<int> outliers;  // sample indices
  std::vector<std::pair<double, double>> phi_range;  // per series
};

// A pull test of the bundled carrier on the known curve: for each pull force
// the side swing that Eq. (2) puts in equilibrium (bisection; Eq. (2) minus
// the curve increases with phi), then instrument noise (load cell 6 N,
// inclinometers 0.03 deg, pull direction 0.2 deg) and two slipped
// inclinometer readings (+1.8 deg and -2.0 deg) at known points.
SyntheticPullTest MakeSyntheticPullTest(unsigned seed) {
  const PullTestGeometry g = BundledGeometry();
  std::mt19937 random(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> pull_angle(-3.0 * kDeg, 8.0 * kDeg);
  SyntheticPullTest test;
  const double tensions[] = {120e3, 150e3, 180e3};
  int line = 2;
  for (int s = 0; s < 3; ++s) {
    double lo = 1e9, hi = -1e9;
    for (int k = -12; k <= 12; ++k) {
      const double F = 700.0 * k / 12.0;
      const double gamma = pull_angle(random);
      auto equilibrium = [&](double phi) {
        return LinerMomentFromPullTest(g, F, gamma, phi, 0.86 * phi) - KnownMoment(phi, tensions[s]);
      };
      double a = -40 * kDeg, b = 40 * kDeg;
      for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        (equilibrium(m) > 0.0 ? b : a) = m;
      }
      const double phi = 0.5 * (a + b);
      double phi_measured = phi + 0.03 * kDeg * unit(random);
      const double beta_measured = 0.86 * phi + 0.03 * kDeg * unit(random);
      const double F_measured = F + 6.0 * unit(random);
      const double gamma_measured = gamma + 0.2 * kDeg * unit(random);
      const int index = static_cast<int>(test.samples.size());
      if ((s == 0 && k == 8) || (s == 1 && k == 2)) {
        phi_measured += (s == 0 ? 1.8 : -2.0) * kDeg;
        test.outliers.push_back(index);
      } else {
        lo = std::min(lo, phi);
        hi = std::max(hi, phi);
      }
      test.samples.push_back({phi_measured, tensions[s],
                              LinerMomentFromPullTest(g, F_measured, gamma_measured, phi_measured, beta_measured),
                              s + 1, line++});
    }
    test.phi_range.emplace_back(lo, hi);
  }
  return test;
}

TEST(LinerMomentFit, RecoversAKnownCurveThroughEquation2WithNoiseAndOutliers) {
  int covered = 0, evaluated = 0;
  double worst_relative = 0.0, sigma_sum = 0.0;
  for (unsigned seed : {11u, 12u, 13u, 14u, 15u}) {
    const SyntheticPullTest test = MakeSyntheticPullTest(seed);
    const LinerMomentFit fit = LinerMomentFit::Fit(test.samples, DefaultLinerModels(test.samples));
    EXPECT_EQ(fit.chosen().name, "saturating") << "seed " << seed;

    // The two slipped readings, and only they, are flagged.
    std::vector<int> flagged;
    for (const DownWeightedPoint& d : fit.down_weighted()) flagged.push_back(d.sample);
    EXPECT_EQ(flagged, test.outliers) << "seed " << seed;

    // Within 1 % of the known curve's span everywhere in the measured range of
    // each series, and at a tension between the series (165 kN).
    const double tensions[] = {120e3, 150e3, 180e3, 165e3};
    for (int s = 0; s < 4; ++s) {
      const double lo = s < 3 ? test.phi_range[s].first : test.phi_range[2].first;
      const double hi = s < 3 ? test.phi_range[s].second : test.phi_range[2].second;
      const double span = KnownMoment(lo, tensions[s]) - KnownMoment(hi, tensions[s]);
      double worst = 0.0;
      for (int i = 0; i <= 100; ++i) {
        const double phi = lo + (hi - lo) * i / 100.0;
        const double known = KnownMoment(phi, tensions[s]);
        const LinerMomentFit::Value v = fit.MomentWithBand(phi, tensions[s]);
        worst = std::max(worst, std::abs(v.M_Nm - known));
        if (std::abs(phi) > 1e-3 * kDeg) {  // the odd forms are exact at phi = 0
          ++evaluated;
          covered += (v.lo_Nm <= known && known <= v.hi_Nm) ? 1 : 0;
        }
      }
      EXPECT_LT(worst, 0.01 * span) << "seed " << seed << " tension " << tensions[s];
      worst_relative = std::max(worst_relative, worst / span);
    }
    // The noise scale matches what was put in: 6 N at the 2.6 m pull lever
    // (15.6 N m) and 0.03 deg of inclinometer on a curve that is stiff near zero.
    sigma_sum += fit.noise_scale_Nm();
    EXPECT_GT(fit.noise_scale_Nm(), 12.0);
    EXPECT_LT(fit.noise_scale_Nm(), 22.0);
  }
  // A 95 % confidence band covers the true curve at nearly every point.
  EXPECT_GT(static_cast<double>(covered) / evaluated, 0.85) << covered << " of " << evaluated;
  std::cout << "known-curve recovery: worst error " << 100.0 * worst_relative << " % of span, band covers "
            << covered << " of " << evaluated << " points, mean noise scale " << sigma_sum / 5.0 << " N m\n";
}

TEST(LinerMomentFit, BundledPullTestFitsToTheInstrumentNoise) {
  const PullTest test = ReadPullTest(kSource + "/data/reference/pulltest/liner-pulltest.csv");
  const auto samples = SamplesOf(test, BundledGeometry());
  const LinerMomentFit fit = LinerMomentFit::Fit(samples, DefaultLinerModels(samples));
  EXPECT_EQ(fit.chosen().name, "saturating");
  // Residual RMS of the same size as the synthetic test's instrument noise
  // (load cell 6 N ~ 15.6 N m at the pull lever, inclinometer 0.03 deg).
  EXPECT_GT(fit.residual_rms_Nm(), 10.0);
  EXPECT_LT(fit.residual_rms_Nm(), 22.0);
  // The two readings that the inclinometer slipped on (lines 21 and 41 of the
  // CSV: phi out of sequence with the pull force) are the ones flagged.
  ASSERT_EQ(fit.down_weighted().size(), 2u);
  EXPECT_EQ(fit.down_weighted()[0].line, 21);
  EXPECT_EQ(fit.down_weighted()[1].line, 41);
  // The band is finite and narrower than 5 % of the moment at 5 degrees.
  const LinerMomentFit::Value v = fit.MomentWithBand(5 * kDeg, 180e3);
  EXPECT_LT(v.M_Nm, 0.0);
  EXPECT_GT(v.hi_Nm - v.lo_Nm, 0.0);
  EXPECT_LT(v.hi_Nm - v.lo_Nm, 0.05 * std::abs(v.M_Nm));
  // Every candidate was scored, the choice has the smallest cross-validation RMS.
  for (const LinerModelCandidate& c : fit.candidates()) {
    EXPECT_TRUE(c.converged) << c.name << ": " << c.message;
    EXPECT_GE(c.cross_validation_rms_Nm, fit.chosen().cross_validation_rms_Nm);
  }
}

TEST(LinerMomentFit, BandGradientMatchesCentralDifferences) {
  const SyntheticPullTest test = MakeSyntheticPullTest(3);
  for (const auto& model : DefaultLinerModels(test.samples)) {
    Eigen::VectorXd p = model->InitialParameters(test.samples, 150e3);
    for (double phi : {-9 * kDeg, 0.7 * kDeg, 6 * kDeg}) {
      const double tau = 0.13;
      Eigen::VectorXd g(p.size());
      model->Moment(p.data(), phi, tau, g.data());
      // The step 1e-6 max(1, |p_i|) of each parameter: differences in the
      // scaled parameters s_i = p_i / D_i, D_i = max(1, |p_i|), at h = 1e-6.
      const Eigen::VectorXd D = p.cwiseAbs().cwiseMax(1.0);
      const Eigen::VectorXd fd =
          CentralDifferenceGradient(
              [&](const Eigen::VectorXd& s) {
                const Eigen::VectorXd scaled = s.cwiseProduct(D);
                return model->Moment(scaled.data(), phi, tau);
              },
              p.cwiseQuotient(D), 1e-6)
              .cwiseQuotient(D);
      // Entry by entry, each against its own relative bound as before.
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        EXPECT_TRUE(MatchesCentralDifferences(g.segment<1>(i), fd.segment<1>(i), 0.0,
                                              1e-6 * std::max(1.0, std::abs(fd(i)))))
            << model->name() << " parameter " << i;
      }
    }
  }
}

TEST(LinerMomentFit, ModelFormsAreOddRightingMoments) {
  const SyntheticPullTest test = MakeSyntheticPullTest(4);
  for (const auto& model : DefaultLinerModels(test.samples)) {
    const Eigen::VectorXd p = model->InitialParameters(test.samples, 150e3);
    for (double phi : {0.5 * kDeg, 4 * kDeg, 12 * kDeg}) {
      EXPECT_NEAR(model->Moment(p.data(), -phi, 0.1), -model->Moment(p.data(), phi, 0.1), 1e-9) << model->name();
      EXPECT_LT(model->Moment(p.data(), phi, 0.1), 0.0) << model->name();
    }
  }
}

TEST(LinerMomentFit, SingleTensionFitsWithTensionTermsHeld) {
  SyntheticPullTest test = MakeSyntheticPullTest(5);
  std::vector<LinerMomentSample> one;
  for (const LinerMomentSample& s : test.samples)
    if (s.series == 3) one.push_back(s);
  const LinerMomentFit fit = LinerMomentFit::Fit(one, DefaultLinerModels(one));
  EXPECT_NEAR(fit.Moment(6 * kDeg, 180e3), KnownMoment(6 * kDeg, 180e3), 25.0);
  for (int i : fit.model().tension_parameter_indices()) EXPECT_EQ(fit.parameters()(i), 0.0);
}

TEST(LinerMomentFit, TooFewPointsIsAnInputError) {
  SyntheticPullTest test = MakeSyntheticPullTest(6);
  test.samples.resize(9);
  try {
    LinerMomentFit::Fit(test.samples, DefaultLinerModels(test.samples));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few points: 9"), std::string::npos) << e.what();
  }
}

TEST(LinerMomentFit, AllPhiEqualIsAnInputError) {
  SyntheticPullTest test = MakeSyntheticPullTest(6);
  for (LinerMomentSample& s : test.samples) s.phi_rad = 0.05;
  EXPECT_THROW(LinerMomentFit::Fit(test.samples, DefaultLinerModels(test.samples)), InputError);
}

TEST(LinerMomentFit, NonConvergenceIsASolverErrorThatSaysSo) {
  const SyntheticPullTest test = MakeSyntheticPullTest(7);
  LinerMomentFitOptions options;
  options.max_iterations = 1;
  std::vector<std::unique_ptr<LinerMomentModel>> saturating_only;
  saturating_only.push_back(MakeSaturatingLinerModel());
  try {
    LinerMomentFit::Fit(test.samples, std::move(saturating_only), options);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simchair::liner_moment_fit_test
