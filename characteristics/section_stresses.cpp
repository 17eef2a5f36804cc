#include "characteristics/section_stresses.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "meshes/beam_section.h"

namespace simchair {
namespace {

constexpr double kMillimetre = 1e-3;
constexpr double kPi = std::numbers::pi;

[[noreturn]] void Reject(const std::string& where, const std::string& designation, const std::string& why) {
  throw InputError(where + ": designation \"" + designation + "\" " + why +
                   "; expected \"ROUND D\" (solid round), \"CHS DxT\" (circular tube, outer diameter x wall) or "
                   "\"RECT BxH\" (solid rectangle, B along x1, H along y1), all in mm, e.g. \"ROUND 60\"");
}

std::string Millimetres(double value) {
  std::string text = std::to_string(value);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

SectionProperties Round(double D_mm, double t_mm, const std::string& description) {
  const double R = 0.5 * D_mm * kMillimetre;
  const double r = t_mm > 0.0 ? R - t_mm * kMillimetre : 0.0;
  SectionProperties s;
  s.shape = SectionProperties::Shape::kRound;
  s.description = description;
  s.area_m2 = kPi * (R * R - r * r);
  s.I_x_m4 = s.I_y_m4 = kPi / 4.0 * (std::pow(R, 4) - std::pow(r, 4));
  s.W_x_m3 = s.W_y_m3 = s.I_x_m4 / R;
  s.W_t_m3 = 2.0 * s.I_x_m4 / R;  // polar moment over R
  const double k = 4.0 / 3.0 * (R * R + R * r + r * r) / (R * R + r * r);  // tau_max / (Q/A)
  s.shear_area_x_m2 = s.shear_area_y_m2 = s.area_m2 / k;
  s.half_width_x_m = s.half_width_y_m = R;
  return s;
}

SectionProperties Rectangle(double B_mm, double H_mm, const std::string& description) {
  const double B = B_mm * kMillimetre, H = H_mm * kMillimetre;
  SectionProperties s;
  s.shape = SectionProperties::Shape::kRectangle;
  s.description = description;
  s.area_m2 = B * H;
  s.I_x_m4 = B * H * H * H / 12.0;  // about x1: the height H along y1 bends
  s.I_y_m4 = H * B * B * B / 12.0;
  s.W_x_m3 = s.I_x_m4 / (0.5 * H);
  s.W_y_m3 = s.I_y_m4 / (0.5 * B);
  const double a = std::max(B, H), b = std::min(B, H);
  s.W_t_m3 = RectangleTorsionFactors(a / b).k2 * a * b * b;
  s.shear_area_x_m2 = s.shear_area_y_m2 = 2.0 * s.area_m2 / 3.0;  // tau_max = 1.5 Q/A on the neutral axis
  s.half_width_x_m = 0.5 * B;
  s.half_width_y_m = 0.5 * H;
  return s;
}

// The point at angle theta on a round (or explicit) section's outline.
CriticalPoint OutlinePoint(const SectionProperties& s, const char* name, double theta, double radius) {
  const double c = std::round(std::cos(theta) * 1e15) / 1e15, n = std::round(std::sin(theta) * 1e15) / 1e15;
  CriticalPoint p;
  p.name = name;
  p.x_m = radius * c;
  p.y_m = radius * n;
  p.sigma_per_N = 1.0 / s.area_m2;
  p.sigma_per_Mb_x = n / s.W_x_m3;    // y / I_x at y = R sin(theta)
  p.sigma_per_Mb_y = -c / s.W_y_m3;   // -x / I_y
  p.tau_per_T = 1.0 / s.W_t_m3;
  p.tau_per_Q_x = -n / s.shear_area_x_m2;  // Q . t, t = (-sin, cos)
  p.tau_per_Q_y = c / s.shear_area_y_m2;
  return p;
}

}  // namespace

RectangleTorsion RectangleTorsionFactors(double aspect_ratio) {
  const double ratio = aspect_ratio;  // a / b >= 1
  double sum_j = 0.0, sum_tau = 0.0;
  for (int n = 1; n < 200; n += 2) {
    const double arg = n * kPi * ratio / 2.0;
    sum_j += std::tanh(arg) / std::pow(n, 5);
    sum_tau += arg > 700.0 ? 0.0 : 1.0 / (n * n * std::cosh(arg));
  }
  RectangleTorsion f;
  f.k1 = (1.0 - 192.0 / std::pow(kPi, 5) / ratio * sum_j) / 3.0;
  f.k2 = f.k1 / (1.0 - 8.0 / (kPi * kPi) * sum_tau);
  return f;
}

SectionProperties SectionPropertiesFromDesignation(const std::string& designation, const std::string& where) {
  SectionDesignation parsed;
  try {
    parsed = ParseSectionDesignation(designation, where, 1);
  } catch (const InputError&) {
    Reject(where, designation, "is not a section designation");
  }
  const std::vector<double>& d = parsed.dimensions_mm;
  if ((parsed.kind == "ROUND" || parsed.kind == "RD") && d.size() == 1)
    return Round(d[0], 0.0, "ROUND " + Millimetres(d[0]));
  if (parsed.kind == "CHS" && d.size() == 2) {
    if (!(2.0 * d[1] < d[0])) Reject(where, designation, "has a wall of half the diameter or more (use ROUND D)");
    return Round(d[0], d[1], "CHS " + Millimetres(d[0]) + "x" + Millimetres(d[1]));
  }
  if (parsed.kind == "RECT" && d.size() == 2)
    return Rectangle(d[0], d[1], "RECT " + Millimetres(d[0]) + "x" + Millimetres(d[1]));
  Reject(where, designation, "is of an unknown kind or number of dimensions");
}

SectionProperties SectionPropertiesOf(const GripSectionParameters& section) {
  if (!section.designation.empty())
    return SectionPropertiesFromDesignation(section.designation, section.where + ".designation");
  SectionProperties s;
  s.shape = SectionProperties::Shape::kExplicit;
  s.description = "explicit";
  s.area_m2 = section.area_m2;
  s.I_x_m4 = section.I_x_m4;
  s.I_y_m4 = section.I_y_m4;
  s.W_x_m3 = section.W_x_m3;
  s.W_y_m3 = section.W_y_m3;
  s.W_t_m3 = section.W_t_m3;
  s.shear_area_x_m2 = section.shear_area_x_m2;
  s.shear_area_y_m2 = section.shear_area_y_m2;
  for (const double v : {s.area_m2, s.W_x_m3, s.W_y_m3, s.W_t_m3, s.shear_area_x_m2, s.shear_area_y_m2})
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(section.where + ": explicit section properties must be positive and finite "
                                       "(area, W_x, W_y, W_t, shear_area_x, shear_area_y)");
  return s;
}

std::vector<CriticalPoint> CriticalPoints(const SectionProperties& s, double K_t_normal, double K_t_shear) {
  static const char* const kNames[8] = {"xp", "xpyp", "yp", "xmyp", "xm", "xmym", "ym", "xpym"};
  std::vector<CriticalPoint> points;
  switch (s.shape) {
    case SectionProperties::Shape::kRound:
      for (int k = 0; k < 8; ++k) points.push_back(OutlinePoint(s, kNames[k], k * kPi / 4.0, s.half_width_x_m));
      break;
    case SectionProperties::Shape::kExplicit:
      for (int k = 0; k < 8; k += 2) {
        points.push_back(OutlinePoint(s, kNames[k], k * kPi / 4.0, 0.0));
        points.back().x_m = points.back().y_m = std::numeric_limits<double>::quiet_NaN();
      }
      break;
    case SectionProperties::Shape::kRectangle:
      for (int k = 0; k < 8; ++k) {
        if (k % 2 == 0) {  // mid-side: the outline formula with the fibre distances
          CriticalPoint p = OutlinePoint(s, kNames[k], k * kPi / 4.0, 0.0);
          p.x_m = (k == 0 ? 1 : k == 4 ? -1 : 0) * s.half_width_x_m;
          p.y_m = (k == 2 ? 1 : k == 6 ? -1 : 0) * s.half_width_y_m;
          points.push_back(p);
        } else {  // corner: biaxial bending, no shear
          CriticalPoint p;
          p.name = kNames[k];
          p.x_m = (k == 1 || k == 7 ? 1 : -1) * s.half_width_x_m;
          p.y_m = (k == 1 || k == 3 ? 1 : -1) * s.half_width_y_m;
          p.sigma_per_N = 1.0 / s.area_m2;
          p.sigma_per_Mb_x = p.y_m / s.I_x_m4;
          p.sigma_per_Mb_y = -p.x_m / s.I_y_m4;
          points.push_back(p);
        }
      }
      break;
  }
  for (CriticalPoint& p : points) {
    p.sigma_per_N *= K_t_normal;
    p.sigma_per_Mb_x *= K_t_normal;
    p.sigma_per_Mb_y *= K_t_normal;
    p.tau_per_T *= K_t_shear;
    p.tau_per_Q_x *= K_t_shear;
    p.tau_per_Q_y *= K_t_shear;
  }
  return points;
}

PointStress StressAt(const CriticalPoint& p, const SectionLoads& l) {
  PointStress s;
  s.sigma_Pa = p.sigma_per_N * l.N_N + p.sigma_per_Mb_x * l.Mb_x_Nm + p.sigma_per_Mb_y * l.Mb_y_Nm;
  s.tau_Pa = p.tau_per_T * l.T_Nm + p.tau_per_Q_x * l.Q_x_N + p.tau_per_Q_y * l.Q_y_N;
  s.von_mises_Pa = std::sqrt(s.sigma_Pa * s.sigma_Pa + 3.0 * s.tau_Pa * s.tau_Pa);
  return s;
}

}  // namespace simchair
