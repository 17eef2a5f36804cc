#include "stages/rubber_fe_cache.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>

#include "core/error.h"
#include "core/spring_table.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kColumns = {"depth_m", "force_x_N", "force_y_N", "force_z_N", "contact_width_m"};

SpringTable CurveTable(const IndentationCurve& c, const std::string& key) {
  SpringTable t;
  t.columns = kColumns;
  t.values.resize(static_cast<Eigen::Index>(c.depth_m.size()), 5);
  for (size_t i = 0; i < c.depth_m.size(); ++i) {
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    t.values(r, 0) = c.depth_m[i];
    t.values.block<1, 3>(r, 1) = c.force_N[i].transpose();
    t.values(r, 4) = c.contact_width_m[i];
  }
  t.metadata = NewTableMetadata("simchair rubber (FE cache)", key);
  t.metadata.entries = {{"newton_iterations", std::to_string(c.newton_iterations)},
                        {"cutbacks", std::to_string(c.cutbacks)},
                        {"elements", std::to_string(c.elements)}};
  return t;
}

IndentationCurve CurveOf(const SpringTable& t) {
  IndentationCurve c;
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    c.depth_m.push_back(t.values(r, 0));
    c.force_N.push_back(t.values.block<1, 3>(r, 1).transpose());
    c.contact_width_m.push_back(t.values(r, 4));
  }
  auto count = [&](const char* key) {
    const std::string* v = t.metadata.Find(key);
    if (v == nullptr) throw InputError(std::string("FE cache: no ") + key);
    return std::stoi(*v);
  };
  c.newton_iterations = count("newton_iterations");
  c.cutbacks = count("cutbacks");
  c.elements = count("elements");
  return c;
}

bool IsPicture(const fs::path& p) { return p.extension() == ".vtu" || p.extension() == ".pvd"; }

}  // namespace

namespace {

// The entry's curves, or nullopt when it is absent or damaged.
std::optional<RubberFeSolution> ReadCurves(const fs::path& entry) {
  std::ifstream list(entry / "models.txt");
  if (!list) return std::nullopt;
  RubberFeSolution s;
  try {
    for (std::string name; std::getline(list, name);) {
      if (name.empty()) continue;
      TableReadOptions options;
      options.required_columns = kColumns;
      options.layout = TableLayout::kFree;
      s.curves.push_back(CurveOf(ReadSpringTable(entry / (name + ".curve.csv"), options)));
      s.model_names.push_back(name);
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (s.model_names.empty()) return std::nullopt;
  return s;
}

}  // namespace

std::optional<RubberFeSolution> LoadRubberFeSolution(const fs::path& cache_dir, const std::string& key,
                                                     const fs::path& vtk_dir) {
  const fs::path entry = cache_dir / key;
  std::optional<RubberFeSolution> s = ReadCurves(entry);
  if (!s) return std::nullopt;
  try {
    for (const auto& f : fs::directory_iterator(entry))
      if (IsPicture(f.path())) fs::copy_file(f.path(), vtk_dir / f.path().filename(), fs::copy_options::overwrite_existing);
  } catch (const std::exception&) {
    return std::nullopt;   // a damaged entry: solve again
  }
  return s;
}

void StoreRubberFeSolution(const fs::path& cache_dir, const std::string& key, const RubberFeSolution& solution,
                           const fs::path& vtk_dir) {
  // Unique to this process and thread: runs of a sweep (threads, or Slurm
  // tasks on a shared file system) may store the same key at once.
  std::ostringstream tmp_name;
  tmp_name << "." << key << ".tmp." << ::getpid() << "." << std::this_thread::get_id() << "."
           << std::chrono::steady_clock::now().time_since_epoch().count();
  const fs::path tmp = cache_dir / tmp_name.str();
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::ofstream list(tmp / "models.txt");
  for (size_t i = 0; i < solution.model_names.size(); ++i) {
    WriteSpringTable(tmp / (solution.model_names[i] + ".curve.csv"), CurveTable(solution.curves[i], key));
    list << solution.model_names[i] << "\n";
  }
  list.close();
  for (const auto& f : fs::directory_iterator(vtk_dir))
    if (IsPicture(f.path())) fs::copy_file(f.path(), tmp / f.path().filename());
  std::error_code ec;
  // An entry there that LoadRubberFeSolution could not read (damaged by hand)
  // is replaced; a complete one, stored by another run meanwhile, is kept
  // (the rename fails onto a non-empty directory) and this copy dropped.
  if (fs::exists(cache_dir / key) && !ReadCurves(cache_dir / key))
    fs::remove_all(cache_dir / key, ec);
  fs::rename(tmp, cache_dir / key, ec);
  if (ec) fs::remove_all(tmp);
}

}  // namespace simchair
