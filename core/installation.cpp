// The installation file: parsed once, each section by its own reader
// (core/installation_sections.h, through the key-checking TableReader of
// core/installation_toml_reader.h), into the structs of core/installation.h.
#include "core/units.h"
#include "core/installation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>
#include <toml++/toml.h>

#include "core/error.h"
#include "core/user_files.h"
#include "core/installation_sections.h"
#include "core/ring_placement.h"

namespace simchair {
namespace {

void Serialize(const toml::node& node, const std::string& path, std::map<std::string, std::string>& out) {
  std::ostringstream os;
  if (const toml::table* table = node.as_table()) {
    os << toml::toml_formatter(*table, toml::format_flags::none);
    for (const auto& [key, child] : *table) Serialize(child, path.empty() ? std::string(key.str()) :
                                                                     path + "." + std::string(key.str()), out);
  } else if (const toml::array* array = node.as_array()) {
    os << toml::toml_formatter(*array, toml::format_flags::none);
    // Each element too ("load_cases[2]", "load_cases[2].payload[0].at"): a
    // stage may read one load case of the array.
    for (std::size_t i = 0; i < array->size(); ++i) Serialize((*array)[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    os << toml::toml_formatter(node, toml::format_flags::none);
  }
  out[path] = os.str();
}

Installation Read(const toml::table& root, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  installation_toml::TableReader top(root, "", file_name);
  Installation inst;
  inst.source = file;
  // In this order: a section reads the ones before it (the rings their
  // rubbers and the wheel, the load cases the bodies' masses and the seats).
  installation_toml::ReadInstallationName(top.Sub("installation"), &inst);
  installation_toml::ReadRope(top.Sub("rope"), file_name, &inst);
  installation_toml::ReadBullWheel(top.Sub("bull_wheel"), &inst);
  installation_toml::ReadLiner(top.Sub("liner"), base, &inst);
  installation_toml::ReadGrip(top.Sub("grip"), file_name, &inst);
  installation_toml::ReadHangerChair(top.Sub("hanger_chair"), &inst);
  installation_toml::ReadSeats(top.Sub("seats"), &inst);
  installation_toml::ReadRubbers(top.Sub("rubbers"), root, &inst);
  installation_toml::ReadHoldDownRing(top.Sub("hold_down_ring"), file_name, &inst);
  installation_toml::ReadGuideRing(top.Sub("guide_ring"), &inst);
  installation_toml::ReadSimulation(top, &inst);
  installation_toml::ReadLoadCases(top, file_name, &inst);
  if (auto r = top.OptionalSub("fatigue")) inst.fatigue = installation_toml::ReadFatigue(*r, inst);
  if (auto r = top.OptionalSub("sensitivity")) inst.sensitivity = installation_toml::ReadSensitivity(*r);
  top.Finish();
  Serialize(root, "", inst.canonical_sections);
  return inst;
}

}  // namespace

std::string CheckRopeSpeed(double speed_m_per_s, const std::string& what) {
  using installation_toml::Format;
  const std::string range = "expected a rope speed of " + Format(kMinimumRopeSpeed_m_per_s) + " .. " +
                            Format(kMaximumRopeSpeed_m_per_s) + " m/s (the modelled range; chair lifts run at " +
                            Format(kUsualRopeSpeedMin_m_per_s) + " .. " + Format(kUsualRopeSpeedMax_m_per_s) + " m/s)";
  if (!std::isfinite(speed_m_per_s) || speed_m_per_s < kMinimumRopeSpeed_m_per_s ||
      speed_m_per_s > kMaximumRopeSpeed_m_per_s)
    throw InputError(what + " = " + Format(speed_m_per_s) + " m/s: " + range);
  if (speed_m_per_s < kUsualRopeSpeedMin_m_per_s || speed_m_per_s > kUsualRopeSpeedMax_m_per_s)
    return what + ": " + Format(speed_m_per_s) + " m/s is outside the usual chair-lift range " +
           Format(kUsualRopeSpeedMin_m_per_s) + " .. " + Format(kUsualRopeSpeedMax_m_per_s) + " m/s";
  return "";
}

std::string Installation::CanonicalSection(const std::string& dotted_path) const {
  const auto it = canonical_sections.find(dotted_path);
  return it == canonical_sections.end() ? std::string() : it->second;
}

std::string Installation::CanonicalSectionExcept(const std::string& dotted_path,
                                                 const std::vector<std::string>& leaves) const {
  std::string text = CanonicalSection(dotted_path);
  for (const std::string& leaf : leaves) {
    const std::string value = CanonicalSection(dotted_path + "." + leaf);
    if (value.empty()) continue;
    // toml++ writes a table's own values one per line, "key = value".
    const std::string line = leaf + " = " + value;
    std::size_t at = 0;
    while ((at = text.find(line, at)) != std::string::npos) {
      const bool starts = at == 0 || text[at - 1] == '\n';
      const std::size_t end = at + line.size();
      if (starts && (end == text.size() || text[end] == '\n')) break;
      ++at;
    }
    if (at == std::string::npos)
      throw std::logic_error("CanonicalSectionExcept: " + dotted_path + "." + leaf + " is not a value of the table (or named twice)");
    const std::size_t end = at + line.size();
    if (end < text.size()) {
      text.erase(at, end - at + 1);  // the line and its newline
    } else {
      text.erase(at > 0 ? at - 1 : at);  // the last line and the newline before it
    }
  }
  return text;
}

const LoadCase& Installation::FindLoadCase(int id) const {
  std::string ids;
  for (const LoadCase& lc : load_cases) {
    if (lc.id == id) return lc;
    ids += (ids.empty() ? "" : ", ") + std::to_string(lc.id);
  }
  throw InputError(source.string() + ": no load case with id " + std::to_string(id) + " (the file has " + ids + ")");
}

Installation ParseInstallation(std::string_view toml_text, const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": TOML syntax error: " << e.description();
    throw InputError(os.str());
  }
  return Read(root, file);
}

Installation LoadInstallation(const std::filesystem::path& file) {
  const std::string text = ReadUserFile(file, "an installation file (TOML)", kMaxTomlFileBytes);
  return ParseInstallation(text, std::filesystem::absolute(file).lexically_normal());
}

}  // namespace simchair
