// Cross-section properties of the guide ring's steel members from their
// designations (paper, "3-dimensional, linear beam model", Fig. 11): circular
// hollow sections "CHS DxT" and rectangular hollow sections "RHS HxBxT", all
// dimensions in millimetres as in EN 10210 / EN 10219 tables.
//
// Section axes: x along the member, z along the height H, y along the width B
// (for a CHS both are equivalent). Iy is the second moment about y (bending
// with deflection along z), Iz about z; shear_area_y carries a shear force
// along y, shear_area_z one along z. "SHS BxT" is read as "RHS BxBxT".
//
// Assumptions (docs/ring-model.md):
//  - RHS corners are taken sharp (EN tables round them: A and I come out a few
//    per cent larger than the tables'); the torsion constant is Bredt's for a
//    thin-walled closed section on the wall's centre line.
//  - CHS torsion constant J = polar moment Ip (exact for a circular tube).
//  - Shear areas are stiffness (energy) equivalents: Cowper's (1966) shear
//    coefficient for a hollow circle; for an RHS the web area A H/(H+B)
//    (EN 1993-1-1, 6.2.6(3)(c)), applied in both directions.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace simchair {

struct BeamSection {
  std::string designation;   // normalised, e.g. "CHS 114.3x5"
  double area_m2 = 0.0;
  double Iy_m4 = 0.0;        // about the width axis y
  double Iz_m4 = 0.0;        // about the height axis z
  double J_m4 = 0.0;         // St-Venant torsion constant
  double shear_area_y_m2 = 0.0;
  double shear_area_z_m2 = 0.0;
};

// A designation split into its kind (upper case) and its dimensions in mm:
// "chs 114.3 x 5" -> {"CHS", {114.3, 5}}. Throws InputError naming `where`,
// the designation and the accepted forms unless it is letters followed by
// two or three positive decimals separated by 'x', 'X' or '*'.
struct SectionDesignation {
  std::string kind;
  std::vector<double> dimensions_mm;
};
// `minimum_dimensions` 1 admits a one-dimension form (the grip's "ROUND D").
SectionDesignation ParseSectionDesignation(const std::string& designation, const std::string& where,
                                           std::size_t minimum_dimensions = 2);

// Outer radius and wall of a circular tube "CHS DxT" (mm in, m out): for the
// models that need a round tube (the rubber cushion around the guide ring,
// the CalculiX decks). InputError as above for any other section.
struct CircularTubeDimensions {
  double outer_radius_m = 0.0;
  double wall_m = 0.0;
};
CircularTubeDimensions CircularTubeDimensionsOf(const std::string& designation, const std::string& where);

// Parses "CHS 114.3x5" or "RHS 120x80x6" (case-insensitive kind, 'x' or '*'
// between dimensions, optional spaces). Poisson's ratio enters the CHS shear
// coefficient only. Throws InputError naming `where` (file and key), the
// designation and the accepted forms when it is unknown or inconsistent
// (non-positive dimensions, wall too thick).
BeamSection BeamSectionFromDesignation(const std::string& designation, double poisson_ratio,
                                       const std::string& where);

}  // namespace simchair
