#include "pipeline/input_checks.h"

#include "meshes/beam_section.h"

namespace simchair {

void CheckStageInputs(const Installation& installation) {
  const GuideRingSteelParameters& steel = installation.guide_ring.steel;
  const std::string file = installation.source.string() + ": ";
  // Poisson's ratio enters only the tube's shear coefficient; a bad material
  // is the reader's error already.
  const double nu = steel.shear_modulus_Pa > 0.0 ? steel.youngs_modulus_Pa / (2.0 * steel.shear_modulus_Pa) - 1.0 : 0.3;
  BeamSectionFromDesignation(steel.ring_section, nu, file + "guide_ring.steel.ring_section");
  BeamSectionFromDesignation(steel.foot_section, nu, file + "guide_ring.steel.foot_section");
  // The rubber cushion is modelled around a round tube.
  CircularTubeDimensionsOf(steel.ring_section, file + "guide_ring.steel.ring_section (the rubber cushion model)");
}

}  // namespace simchair
