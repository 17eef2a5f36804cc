#include "characteristics/solver_log.h"

#include <glog/logging.h>

namespace simchair {

void SetSolverLogVerbose(bool verbose) { FLAGS_minloglevel = verbose ? google::GLOG_INFO : google::GLOG_FATAL; }

}  // namespace simchair
