// Ceres writes its diagnostics through glog to stderr (a non-finite
// residual prints ~60 lines of "Residuals: nan" before the fit's own,
// plain error). They are for -v only: this sets glog's threshold for the
// whole process, the CLI calling it once after reading its options.
#pragma once

namespace simchair {

// verbose: every Ceres message (INFO and up); else none below FATAL.
void SetSolverLogVerbose(bool verbose);

}  // namespace simchair
