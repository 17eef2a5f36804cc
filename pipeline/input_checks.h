// Checks of an installation that the file's reader (core) cannot make because
// they need a later layer's parser, made by `check` and before `run` starts
// any stage: the guide ring's section designations (meshes/beam_section), the
// pull-test files (characteristics/pulltest_data), each passage's path,
// initial state and time-series length (dynamics/passage_simulation). Every
// check that needs no computed table is here, so that a run never fails on
// one after its stages have started.
#pragma once

#include <vector>

#include "core/installation.h"

namespace simchair {

struct StageInputChecks {
  // --allow-tension-extrapolation: a liner fit far outside the pull test's
  // tensions (stages/fit_liner_stage.h).
  bool allow_tension_extrapolation = false;
  // Every [fatigue] spectrum entry's speed one of rope.speeds (a typo,
  // speed = 2.65, made the fatigue section vanish); off for a sweep's
  // points when its grid sets rope.speeds.
  bool spectrum_speeds_in_rope_speeds = true;
};

// InputError naming the file, the key, the value and the accepted forms.
void CheckStageInputs(const Installation& installation, const StageInputChecks& checks = {});

// CheckPassageInputs (dynamics/passage_simulation.h) of every load case at
// every speed.
void CheckPassages(const Installation& installation, const std::vector<int>& load_case_ids,
                   const std::vector<double>& speeds_m_per_s);

// InputError when a load case id or a speed of a run's choice comes twice:
// each (load case, speed) is one passage folder, simulate/lcN_vV/, and two
// passages must never write one folder.
void CheckEachPassageOnce(const std::vector<int>& load_case_ids, const std::vector<double>& speeds_m_per_s);

}  // namespace simchair
