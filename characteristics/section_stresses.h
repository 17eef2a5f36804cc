// Nominal stresses in the grip's cross-section A-A from its section forces
// (N, Q_x, Q_y, T, Mb_x, Mb_y; dynamics/section_forces.h, normal z1), at fixed
// critical points of the section's outline, by elementary beam theory:
//   sigma = K_t,n (N/A + Mb_x y/I_x - Mb_y x/I_y)   (Navier; at the extreme
//           fibres N/A +- Mb/W)
//   tau   = K_t,s (T/W_t + Q . t / A_s)             (t: the outline's tangent,
//           counter-clockwise about z1; T/W_t the torsional stress at the
//           outline, Q/A_s the largest transverse shear stress, Jourawski)
//   sigma_vM = sqrt(sigma^2 + 3 tau^2)             (von Mises, one normal and
//           one shear component)
// Signs (docs/conventions.md): sigma > 0 tension; Mb_x > 0 stretches the +y1
// fibre, Mb_y > 0 the -x1 fibre (right-handed moments about x1, y1).
//
// Sections, in the axes x1 (first dimension) and y1 (second):
//  - "ROUND D", "CHS DxT" (mm): 8 points every 45 deg on the outer circle;
//    W = I/R, W_t = I_p/R; A_s = A / k, k = 4/3 (solid) and
//    k = 4/3 (R^2 + R r + r^2)/(R^2 + r^2) (tube; 2 for a thin wall), the peak
//    of Jourawski's shear flow on the neutral axis; tau from Q varies as
//    cos of the angle from that axis around the circle (exact for Jourawski's
//    chord average).
//  - "RECT BxH" (mm, B along x1): the 4 corners (sigma of biaxial bending;
//    no shear at a free corner) and the 4 mid-sides (sigma of one bending
//    moment, tau of T and Q). W_t = J/(b k) from Saint-Venant's series
//    (Timoshenko & Goodier, Theory of Elasticity, section 109): the largest
//    torsional stress, at the middle of the long sides; it is applied at the
//    short sides too (conservative; exact for a square). A_s = 2A/3.
//  - explicit properties (A, W_x, W_y, W_t, A_s,x, A_s,y): the 4 extreme
//    fibres +x1, +y1, -x1, -y1, as for the round section.
#pragma once

#include <string>
#include <vector>

#include "core/installation_parameters.h"

namespace simchair {

// Section forces at A-A (N, N m), as the dynamics layer writes them.
struct SectionLoads {
  double N_N = 0.0, Q_x_N = 0.0, Q_y_N = 0.0, T_Nm = 0.0, Mb_x_Nm = 0.0, Mb_y_Nm = 0.0;
};

struct SectionProperties {
  enum class Shape { kRound, kRectangle, kExplicit };
  Shape shape = Shape::kExplicit;
  std::string description;      // "ROUND 60", "CHS 60x8", "RECT 50x70", "explicit"
  double area_m2 = 0.0;
  double I_x_m4 = 0.0, I_y_m4 = 0.0;   // 0 when an explicit section did not give them
  double W_x_m3 = 0.0, W_y_m3 = 0.0, W_t_m3 = 0.0;
  double shear_area_x_m2 = 0.0, shear_area_y_m2 = 0.0;
  double half_width_x_m = 0.0, half_width_y_m = 0.0;  // extreme fibre distances (0: explicit)
};

// From "ROUND D", "CHS DxT" or "RECT BxH" (mm; the designation parser of
// meshes/beam_section.h). InputError naming `where`, the designation and the
// accepted forms.
SectionProperties SectionPropertiesFromDesignation(const std::string& designation, const std::string& where);
// From the installation's description (designation or explicit properties).
SectionProperties SectionPropertiesOf(const GripSectionParameters& section);

// Saint-Venant torsion of a solid a x b rectangle (a >= b): J = k1 a b^3 and
// tau_max = T / (k2 a b^2) at the middle of the long sides.
struct RectangleTorsion {
  double k1 = 0.0, k2 = 0.0;
};
RectangleTorsion RectangleTorsionFactors(double aspect_ratio);  // a/b >= 1

// A critical point: its name (the column suffix: xp = +x1 fibre, xpyp the
// +x1 +y1 corner or the 45 deg point, ...), its position (m, NaN for an
// explicit section) and the linear maps from the loads to its stresses (K_t
// included).
struct CriticalPoint {
  std::string name;
  double x_m = 0.0, y_m = 0.0;
  double sigma_per_N = 0.0, sigma_per_Mb_x = 0.0, sigma_per_Mb_y = 0.0;  // 1/m^2, 1/m^3
  double tau_per_T = 0.0, tau_per_Q_x = 0.0, tau_per_Q_y = 0.0;         // 1/m^3, 1/m^2
};

std::vector<CriticalPoint> CriticalPoints(const SectionProperties& section, double K_t_normal = 1.0,
                                          double K_t_shear = 1.0);

struct PointStress {
  double sigma_Pa = 0.0, tau_Pa = 0.0, von_mises_Pa = 0.0;
};
PointStress StressAt(const CriticalPoint& point, const SectionLoads& loads);

}  // namespace simchair
