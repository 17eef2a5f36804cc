#include "meshes/beam_section.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace simchair {
namespace {

constexpr double kMillimetre = 1e-3;

[[noreturn]] void ThrowUnknown(const std::string& where, const std::string& designation,
                               const std::string& why) {
  throw InputError(where + ": section \"" + designation + "\" " + why +
                   "; expected \"CHS DxT\" (circular hollow section, outer diameter x wall, mm) "
                   "or \"RHS HxBxT\" (rectangular hollow section, height x width x wall, mm), "
                   "e.g. \"CHS 114.3x5\" or \"RHS 120x80x6\"");
}

std::string FormatMillimetres(double value_mm) {
  std::ostringstream out;
  out << value_mm;
  return out.str();
}

// Cowper, G. R. (1966), "The shear coefficient in Timoshenko's beam theory",
// J. Appl. Mech. 33, 335-340: hollow circle with inner/outer radius ratio m.
double CowperHollowCircleShearCoefficient(double m, double nu) {
  const double s = (1.0 + m * m) * (1.0 + m * m);
  return 6.0 * (1.0 + nu) * s / ((7.0 + 6.0 * nu) * s + (20.0 + 12.0 * nu) * m * m);
}

BeamSection CircularHollowSection(double D_mm, double t_mm, double nu, const std::string& where,
                                  const std::string& designation) {
  if (!(2.0 * t_mm < D_mm)) ThrowUnknown(where, designation, "has a wall thicker than half the diameter");
  const double D = D_mm * kMillimetre;
  const double d = (D_mm - 2.0 * t_mm) * kMillimetre;
  const double pi = std::numbers::pi;
  BeamSection s;
  s.designation = "CHS " + FormatMillimetres(D_mm) + "x" + FormatMillimetres(t_mm);
  s.area_m2 = pi / 4.0 * (D * D - d * d);
  s.Iy_m4 = pi / 64.0 * (std::pow(D, 4) - std::pow(d, 4));
  s.Iz_m4 = s.Iy_m4;
  s.J_m4 = 2.0 * s.Iy_m4;  // polar moment: exact St-Venant constant of a tube
  const double kappa = CowperHollowCircleShearCoefficient(d / D, nu);
  s.shear_area_y_m2 = kappa * s.area_m2;
  s.shear_area_z_m2 = kappa * s.area_m2;
  return s;
}

BeamSection RectangularHollowSection(double H_mm, double B_mm, double t_mm, const std::string& where,
                                     const std::string& designation) {
  if (!(2.0 * t_mm < H_mm && 2.0 * t_mm < B_mm)) {
    ThrowUnknown(where, designation, "has a wall thicker than half the height or width");
  }
  const double H = H_mm * kMillimetre;
  const double B = B_mm * kMillimetre;
  const double t = t_mm * kMillimetre;
  const double h = H - 2.0 * t;
  const double b = B - 2.0 * t;
  BeamSection s;
  s.designation = "RHS " + FormatMillimetres(H_mm) + "x" + FormatMillimetres(B_mm) + "x" +
                  FormatMillimetres(t_mm);
  s.area_m2 = B * H - b * h;
  s.Iy_m4 = (B * H * H * H - b * h * h * h) / 12.0;
  s.Iz_m4 = (H * B * B * B - h * b * b * b) / 12.0;
  // Bredt: J = 4 Am^2 t / pm on the wall's centre line.
  const double Hm = H - t;
  const double Bm = B - t;
  s.J_m4 = 4.0 * (Hm * Bm) * (Hm * Bm) * t / (2.0 * (Hm + Bm));
  s.shear_area_z_m2 = s.area_m2 * H / (H + B);
  s.shear_area_y_m2 = s.area_m2 * B / (H + B);
  return s;
}

// "<letters> <number> x <number> [x <number>]": spaces around the parts,
// 'x', 'X' or '*' between the numbers, plain decimals (no sign, no exponent);
// nullopt for anything else.
std::optional<SectionDesignation> SplitDesignation(std::string_view rest) {
  const auto skip_spaces = [&rest] {
    while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.remove_prefix(1);
  };
  SectionDesignation parsed;
  skip_spaces();
  while (!rest.empty() && std::isalpha(static_cast<unsigned char>(rest.front()))) {
    parsed.kind += static_cast<char>(std::toupper(static_cast<unsigned char>(rest.front())));
    rest.remove_prefix(1);
  }
  if (parsed.kind.empty()) return std::nullopt;
  while (true) {
    skip_spaces();
    const bool plain = !rest.empty() && (std::isdigit(static_cast<unsigned char>(rest.front())) || rest.front() == '.');
    double value = 0.0;
    const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), value, std::chars_format::fixed);
    if (!plain || error != std::errc() || parsed.dimensions_mm.size() == 3) return std::nullopt;
    parsed.dimensions_mm.push_back(value);
    rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
    skip_spaces();
    if (rest.empty()) return parsed;
    if (rest.front() != 'x' && rest.front() != 'X' && rest.front() != '*') return std::nullopt;
    rest.remove_prefix(1);
  }
}

}  // namespace

SectionDesignation ParseSectionDesignation(const std::string& designation, const std::string& where,
                                           std::size_t minimum_dimensions) {
  const std::optional<SectionDesignation> parsed = SplitDesignation(designation);
  if (!parsed || parsed->dimensions_mm.size() < minimum_dimensions) ThrowUnknown(where, designation, "is not a known designation");
  for (double v : parsed->dimensions_mm) {
    if (!(v > 0.0) || !std::isfinite(v)) ThrowUnknown(where, designation, "has a non-positive dimension");
  }
  return *parsed;
}

CircularTubeDimensions CircularTubeDimensionsOf(const std::string& designation, const std::string& where) {
  const SectionDesignation parsed = ParseSectionDesignation(designation, where);
  const bool tube = parsed.kind == "CHS" && parsed.dimensions_mm.size() == 2;
  if (!tube || !(2.0 * parsed.dimensions_mm[1] < parsed.dimensions_mm[0])) {
    // Only a round tube will do here: the message names that form alone.
    throw InputError(where + ": section \"" + designation + "\" " +
                     (tube ? "has a wall thicker than half the diameter" : "is not a circular tube") +
                     "; expected \"CHS DxT\" (circular hollow section, outer diameter x wall, mm), "
                     "e.g. \"CHS 114.3x5\"");
  }
  const double D_mm = parsed.dimensions_mm[0], t_mm = parsed.dimensions_mm[1];
  return {0.5 * D_mm * kMillimetre, t_mm * kMillimetre};
}

BeamSection BeamSectionFromDesignation(const std::string& designation, double poisson_ratio,
                                       const std::string& where) {
  const SectionDesignation parsed = ParseSectionDesignation(designation, where);
  const std::string& kind = parsed.kind;
  std::vector<double> dims = parsed.dimensions_mm;
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5)) {
    throw InputError(where + ": Poisson's ratio " + std::to_string(poisson_ratio) +
                     " (from E and G) is outside (-1, 0.5)");
  }
  if (kind == "CHS") {
    if (dims.size() != 2) ThrowUnknown(where, designation, "needs two dimensions (DxT) for a CHS");
    return CircularHollowSection(dims[0], dims[1], poisson_ratio, where, designation);
  }
  if (kind == "RHS" || kind == "SHS") {
    if (kind == "SHS" && dims.size() == 2) dims = {dims[0], dims[0], dims[1]};
    if (dims.size() != 3) ThrowUnknown(where, designation, "needs three dimensions (HxBxT) for an RHS");
    return RectangularHollowSection(dims[0], dims[1], dims[2], where, designation);
  }
  ThrowUnknown(where, designation, "is of an unknown kind \"" + kind + "\"");
}

}  // namespace simchair
