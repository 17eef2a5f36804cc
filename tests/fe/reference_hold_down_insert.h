// Test helper: the hold-down ring's rubber insert of
// data/reference/saloberkopf-like.toml, built by hand (unit tests do not
// parse the file), frictionless, on a coarse mesh to 20 % depth in 4
// increments: small enough for a unit test.
#pragma once

#include "core/installation.h"

namespace simchair::testing {

inline HoldDownRingParameters CoarseReferenceInsert() {
  HoldDownRingParameters hd;
  hd.head_radius_m = 0.03;
  hd.insert_thickness_m = 0.025;
  hd.insert_width_m = 0.06;
  hd.contact_length_m = 0.08;   // the length assumed before issue 30 calibrated 0.018 m (no test here depends on it)
  hd.friction = 0.0;
  hd.rubber = RubberMaterial{"hold_down_rubber", RubberMaterial::Model::kMooneyRivlin, 0.55e6, 0.14e6, 1.0e9};
  hd.model.element_size_m = 0.025 / 3.0;
  hd.model.contact_element_size_m = 0.025 / 6.0;
  hd.model.max_depth_fraction = 0.2;
  hd.model.depth_increments = 4;
  return hd;
}

}  // namespace simchair::testing
