// `simchair check FILE`: validates an installation file and prints, per load
// case, the mass, the centre of mass from A and the static pose on the straight
// rope beside Table 1's initial side swing phi0.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "core/installation.h"
#include "core/mass_properties.h"
#include "core/ring_placement.h"
#include "stages/rubber_stage.h"
#include "dynamics/section_stress_history.h"
#include "pipeline/command.h"
#include "pipeline/input_checks.h"

namespace simchair {
namespace {

// Whether a load case's entry swing reaches a ring's nominal contact angle
// (docs/dynamics.md "Lead-ins"): phi0 and, with the entry-swing envelope,
// the other turning point 2 phi_rest - phi0 of the free swing about the rest
// angle. A ring without a lead-in is then in place where the carrier enters,
// and simulate refuses the passage that starts inside it.
void WarnOfEntrySwingIntoARing(const Installation& installation, double tube_outer_radius_m, const Log& log) {
  const double deg = 180.0 / std::numbers::pi;
  // The contact angles at the entry instant: A on the wheel before its lift
  // ramp (the nominal state's 6 mm lift brings the head ~1.75 deg closer).
  Installation inst = installation;
  inst.bull_wheel.entry_lift_m = 0.0;
  const double hold_down_angle_rad = NominalHoldDownContactAngle_rad(inst);
  const double guide_angle_rad = NominalGuideRingContactAngle_rad(inst, tube_outer_radius_m);
  const int phases = inst.simulation.entry_swing_phases;
  for (const LoadCase& lc : inst.load_cases) {
    const double phi_rest = StaticPoseOnStraightRope(inst, lc).phi_rad;
    const double other = 2.0 * phi_rest - lc.phi0_rad;
    const double lowest = phases > 0 ? std::min(lc.phi0_rad, other) : lc.phi0_rad;
    const double highest = phases > 0 ? std::max(lc.phi0_rad, other) : lc.phi0_rad;
    const auto warn = [&](double phi, const char* ring, double angle, double lead_in, const char* key) {
      char text[640];
      std::snprintf(text, sizeof text,
                    "load case %d: its entry swing reaches phi = %+.2f deg (%s), past the %s's contact angle %+.2f deg "
                    "at the entry (A not yet lifted): the carrier may enter the wheel inside the ring; %s",
                    lc.id, phi * deg,
                    phases > 0 ? "a turning point of the free swing about the rest angle over the entry-swing envelope"
                               : "phi0",
                    ring, angle * deg,
                    lead_in > 0.0 ? "the ring's lead-in starts it clear"
                                  : "the ring has no lead-in, so simulate refuses such a passage (exit 2): give it one");
      log.Warning(std::string(text) + (lead_in > 0.0 ? "" : std::string(" (") + key + ")"));
    };
    if (lowest <= hold_down_angle_rad)
      warn(lowest, "hold-down ring", hold_down_angle_rad, inst.hold_down_ring.lead_in_angle_rad,
           "[hold_down_ring] lead_in_angle_deg");
    if (highest >= guide_angle_rad)
      warn(highest, "guide ring", guide_angle_rad, inst.guide_ring.lead_in_angle_rad, "[guide_ring] lead_in_angle_deg");
  }
}

}  // namespace

Command RegisterCheckCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "check", "validate an installation file and print each load case's mass and static pose");
  auto file = std::make_shared<std::string>();
  app->add_option("FILE", *file, kInstallationFileHelp)->required();
  auto allow_extrapolation = std::make_shared<bool>(false);
  app->add_flag("--allow-tension-extrapolation", *allow_extrapolation, kAllowTensionExtrapolationHelp);
  return {app, [file, allow_extrapolation](const Log& log) {
            const Installation inst = LoadInstallation(*file);
            CheckStageInputs(inst, {.allow_tension_extrapolation = *allow_extrapolation});
            std::vector<int> ids;
            for (const LoadCase& lc : inst.load_cases) ids.push_back(lc.id);
            CheckPassages(inst, ids, inst.rope.speeds_m_per_s);  // what `run` checks before its stages
            for (const std::string& warning : inst.warnings) log.Warning(warning);
            const auto section_points = SectionAaCriticalPoints(inst.grip.section_aa);  // a bad designation fails here too
            const double deg = 180.0 / std::numbers::pi;
            const double tube_outer_radius = TubeOuterRadius_m(inst.guide_ring.steel.ring_section);
            const double guide_angle = NominalGuideRingContactAngle_rad(inst, tube_outer_radius);
            WarnOfEntrySwingIntoARing(inst, tube_outer_radius, log);
            if (log.level() == Log::Level::kQuiet) return 0;
            std::printf("%s: valid installation \"%s\", %zu load cases\n", file->c_str(), inst.name.c_str(),
                        inst.load_cases.size());
            std::printf("Centre of mass of the whole carrier from A at zero angles (x outside, y along the rope, "
                        "z up); static pose on the straight rope.\n");
            std::printf("%4s  %-34s %10s %9s %9s %9s %14s %12s %11s\n", "LC", "description", "mass_kg", "x_G_m",
                        "y_G_m", "z_G_m", "phi_static_deg", "chi_static_deg", "phi0_deg");
            for (const LoadCase& lc : inst.load_cases) {
              const StaticPose pose = StaticPoseOnStraightRope(inst, lc);
              std::printf("%4d  %-34.34s %10.2f %9.4f %9.4f %9.4f %14.2f %12.2f %11.2f\n", lc.id,
                          lc.description.c_str(), pose.total_mass_kg, pose.p_AG_total.x(), pose.p_AG_total.y(),
                          pose.p_AG_total.z(), pose.phi_rad * deg, pose.chi_rad * deg, lc.phi0_rad * deg);
            }
            std::printf("phi0_deg is Table 1's measured initial side swing; phi_static_deg is the pose with the "
                        "carrier's centre of mass under A.\n");
            // The rings fixed to the wheel, and the contact angles their positions give in the
            // nominal state (A on the arc at the nominal lift, beta = chi = 0): derived, not read.
            const HoldDownRingParameters& hd = inst.hold_down_ring;
            const GuideRingParameters& gr = inst.guide_ring;
            std::printf("hold-down ring: insert at r = %.6f m, z = %.6f m (from the wheel axis and the rope's plane), "
                        "normal %.3f deg below the horizontal; lead-in %.3g deg; contact angle %.4f deg (derived, "
                        "nominal state)\n",
                        hd.insert_radius_m, hd.insert_height_m, hd.insert_normal_rad * deg, hd.lead_in_angle_rad * deg,
                        hd.contact_angle_rad * deg);
            std::printf("guide ring: tube centre line at r = %.6f m, z = %.6f m, cushion reach %.6f m (tube + cushion "
                        "+ arm radius); lead-in %.3g deg; contact angle %.4f deg (derived, nominal state)\n",
                        gr.steel.radius_m, gr.steel.height_m, CushionReach_m(gr, tube_outer_radius),
                        gr.lead_in_angle_rad * deg, guide_angle * deg);
            std::printf("rubbers: loss factor %.3g (hold-down insert, %s), %.3g (guide-ring cushion, %s)\n",
                        hd.rubber.loss_factor, hd.rubber.name.c_str(), gr.rubber.loss_factor, gr.rubber.name.c_str());
            if (section_points) {
              const SectionProperties s = SectionPropertiesOf(inst.grip.section_aa);
              std::printf("section A-A: %s: A = %.6g m^2, W_x = %.6g m^3, W_y = %.6g m^3, W_t = %.6g m^3, "
                          "K_t = %.3g (normal) / %.3g (shear), %zu critical points%s\n",
                          s.description.c_str(), s.area_m2, s.W_x_m3, s.W_y_m3, s.W_t_m3,
                          inst.grip.section_aa.K_t_normal, inst.grip.section_aa.K_t_shear, section_points->size(),
                          inst.fatigue.present ? "; [fatigue] given" : "");
            }
            return 0;
          }};
}

}  // namespace simchair
