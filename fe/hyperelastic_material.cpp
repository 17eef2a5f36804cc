#include "fe/hyperelastic_material.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {

HyperelasticMaterial HyperelasticMaterialFrom(const RubberMaterial& rubber, const std::string& key) {
  auto fail = [&](const std::string& what, double value, const std::string& expected) {
    std::ostringstream s;
    s << key << "." << what << " = " << value << ": expected " << expected;
    throw InputError(s.str());
  };
  if (!(rubber.c10_Pa > 0.0) || !std::isfinite(rubber.c10_Pa)) fail("c10", rubber.c10_Pa, "a positive modulus in Pa");
  if (!(rubber.c01_Pa >= 0.0) || !std::isfinite(rubber.c01_Pa))
    fail("c01", rubber.c01_Pa, "a modulus >= 0 in Pa (0 for neo-Hookean)");
  if (rubber.model == RubberMaterial::Model::kNeoHookean && rubber.c01_Pa != 0.0)
    fail("c01", rubber.c01_Pa, "0 for model = \"neo-hookean\" (use \"mooney-rivlin\")");
  HyperelasticMaterial m{rubber.c10_Pa, rubber.c01_Pa, rubber.bulk_modulus_Pa};
  if (!(rubber.bulk_modulus_Pa >= kMinimumBulkToShearModulus * m.ShearModulus_Pa()) ||
      !std::isfinite(rubber.bulk_modulus_Pa))
    fail("bulk_modulus", rubber.bulk_modulus_Pa,
         "a nearly incompressible rubber: a bulk modulus in Pa of at least " +
             std::to_string(kMinimumBulkToShearModulus) + " x the shear modulus 2 (c10 + c01) = " +
             std::to_string(m.ShearModulus_Pa()));
  return m;
}

Eigen::Matrix3d CauchyStress(const HyperelasticMaterial& m, const Eigen::Matrix3d& F) {
  const double J = F.determinant();
  const Eigen::Matrix3d Bb = std::pow(J, -2.0 / 3.0) * F * F.transpose();
  const double I1b = Bb.trace();
  Eigen::Matrix3d s = (m.c10_Pa + m.c01_Pa * I1b) * Bb - m.c01_Pa * Bb * Bb;
  s -= (s.trace() / 3.0) * Eigen::Matrix3d::Identity();
  return (2.0 / J) * s + m.bulk_modulus_Pa * (J - 1.0) * Eigen::Matrix3d::Identity();
}

double VonMises_Pa(const Eigen::Matrix3d& sigma) {
  const Eigen::Matrix3d d = sigma - (sigma.trace() / 3.0) * Eigen::Matrix3d::Identity();
  return std::sqrt(1.5 * (d.array() * d.array()).sum());
}

}  // namespace simchair
