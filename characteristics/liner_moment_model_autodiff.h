// Private helper of the liner model forms: turns a templated moment functor
//   struct Form { static constexpr int kNumParameters;
//                 template <typename T> T operator()(const T* p, double phi, double tau) const; };
// into a LinerMomentModel with Ceres automatic differentiation for the
// residual and for the parameter gradient of the band.
//
// Internal to characteristics: the fit's Ceres cost functions use it.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>

#include "characteristics/liner_moment_model.h"

namespace simchair::internal {

template <class Form>
class AutoDiffLinerMomentModel : public LinerMomentModel {
 public:
  static constexpr int kN = Form::kNumParameters;
  explicit AutoDiffLinerMomentModel(Form form) : form_(form) {}

  int num_parameters() const override { return kN; }

  double Moment(const double* p, double phi_rad, double tau) const override { return form_(p, phi_rad, tau); }

  double Moment(const double* p, double phi_rad, double tau, double* dM_dp) const override {
    using Jet = ceres::Jet<double, kN>;
    Jet q[kN];
    for (int i = 0; i < kN; ++i) q[i] = Jet(p[i], i);
    const Jet m = form_(q, phi_rad, tau);
    for (int i = 0; i < kN; ++i) dM_dp[i] = m.v[i];
    return m.a;
  }

  ceres::CostFunction* NewResidual(double phi_rad, double tau, double M_measured_Nm,
                                   double sigma_Nm) const override {
    return new ceres::AutoDiffCostFunction<Residual, 1, kN>(
        new Residual{form_, phi_rad, tau, M_measured_Nm, 1.0 / sigma_Nm});
  }

 protected:
  const Form& form() const { return form_; }

 private:
  struct Residual {
    Form form;
    double phi, tau, M, inverse_sigma;
    template <typename T>
    bool operator()(const T* p, T* residual) const {
      residual[0] = (form(p, phi, tau) - M) * inverse_sigma;
      return true;
    }
  };
  Form form_;
};

}  // namespace simchair::internal
