// Checks of an installation that the file's reader (core) cannot make because
// they need a later layer's parser, made by `check` and before `run` starts
// any stage: the guide ring's section designations (meshes/beam_section).
#pragma once

#include "core/installation.h"

namespace simchair {

// InputError naming the file, the key, the value and the accepted forms.
void CheckStageInputs(const Installation& installation);

}  // namespace simchair
