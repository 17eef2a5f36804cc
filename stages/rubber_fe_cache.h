// A content-addressed store of the rubber stage's FE solutions, shared by the
// runs of a sweep or sensitivity study (their stage cache, CACHE/rubber-fe/).
// The FE curves do not depend on the two effective lengths
// (hold_down_ring.contact_length, guide_ring.cushion.contact_length): the
// stage solves its planar models per metre and multiplies by the length
// afterwards. So a run that changes only a length -- the sensitivity study's
// contact-length levels -- finds its FE solution here and writes its tables
// from it, number for number those of a fresh solve (tested), instead of
// solving the insert and the cushion again (docs/sensitivity.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fe/indentation.h"

namespace simchair {

struct RubberFeSolution {
  std::vector<std::string> model_names;     // the models solved, in order
  std::vector<IndentationCurve> curves;     // per metre for the planar models
};

// The cached solution of `key`, its pictures (.vtu, .pvd) copied into
// vtk_dir; nullopt when absent or unreadable (then it is solved again).
std::optional<RubberFeSolution> LoadRubberFeSolution(const std::filesystem::path& cache_dir, const std::string& key,
                                                     const std::filesystem::path& vtk_dir);

// Stores the solution and the pictures in vtk_dir under `key`, atomically
// (a scratch directory renamed; a concurrent writer of the same key wins
// and this copy is dropped).
void StoreRubberFeSolution(const std::filesystem::path& cache_dir, const std::string& key,
                           const RubberFeSolution& solution, const std::filesystem::path& vtk_dir);

}  // namespace simchair
