#include "pipeline/rubber_extension.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/user_files.h"
#include "stages/rubber_stage.h"

namespace simchair {

namespace {

// The next depth fraction for a ring `past_m` onto its steel: at least 0.15
// deeper, or as deep again as it went past, up to the maximum.
double DeeperFraction(double fraction, double past_m, double thickness_m) {
  return std::min(kMaximumExtendedDepthFraction, fraction + std::max(0.15, past_m / thickness_m));
}

std::string PassageName(const SummaryRow& row, double past_m, double computed_m) {
  char text[160];
  std::snprintf(text, sizeof text, "LC%d at %.2f m/s: %.3g mm past the rubber's %.4g mm", row.load_case_id,
                row.speed_m_per_s, 1e3 * past_m, 1e3 * computed_m);
  return text;
}

}  // namespace

std::vector<RubberExtension> RubberExtensionsNeeded(const Installation& installation,
                                                    const std::vector<SummaryRow>& rows) {
  struct Ring {
    const char* key;
    double fraction, thickness_m;
    double SummaryRow::*past;
  };
  const Ring rings[] = {
      {"hold_down_ring.model", installation.hold_down_ring.model.max_depth_fraction,
       installation.hold_down_ring.insert_thickness_m, &SummaryRow::hold_down_ring_on_steel_m},
      {"guide_ring.cushion.model", installation.guide_ring.model.max_depth_fraction,
       installation.guide_ring.cushion_thickness_m, &SummaryRow::guide_ring_on_steel_m}};
  std::vector<RubberExtension> extensions;
  for (const Ring& ring : rings) {
    const SummaryRow* furthest = nullptr;
    for (const SummaryRow& row : rows)
      if (row.*ring.past > 0.0 && (furthest == nullptr || row.*ring.past > (*furthest).*ring.past)) furthest = &row;
    if (furthest == nullptr || !(ring.fraction < kMaximumExtendedDepthFraction - 1e-12)) continue;
    const double past = (*furthest).*ring.past;
    extensions.push_back({ring.key, ring.fraction, DeeperFraction(ring.fraction, past, ring.thickness_m),
                          PassageName(*furthest, past, ring.fraction * ring.thickness_m)});
  }
  return extensions;
}

Installation ExtendedInstallation(const Installation& installation, const std::vector<RubberExtension>& extensions) {
  if (installation.source.empty())
    throw InputError("the rubber curves cannot be extended: the installation has no file to re-read");
  toml::table root;
  try {
    root = toml::parse(ReadUserFile(installation.source, "an installation (TOML)", kMaxTomlFileBytes),
                       installation.source.string());
  } catch (const toml::parse_error& e) {
    throw InputError(installation.source.string() + ": " + std::string(e.description()));
  }
  for (const RubberExtension& e : extensions) {
    toml::table* table = &root;
    std::stringstream path(e.model_key);
    std::string part;
    while (std::getline(path, part, '.')) {
      if (!table->contains(part)) table->insert(part, toml::table{});
      table = (*table)[part].as_table();
      if (table == nullptr) throw InputError(installation.source.string() + ": " + e.model_key + " is not a table");
    }
    table->insert_or_assign("max_depth_fraction", e.to_fraction);
  }
  // The file must be the installation run (not a sweep point's or a study
  // level's text in memory): its rubber unchanged before the keys are set.
  std::ostringstream original;
  original << ReadUserFile(installation.source, "an installation (TOML)", kMaxTomlFileBytes);
  if (RubberStageInputHash(ParseInstallation(original.str(), installation.source)) !=
      RubberStageInputHash(installation))
    throw InputError(installation.source.string() + ": the rubber curves cannot be extended: the installation run "
                     "is not the file's");
  std::ostringstream text;
  text << root << "\n";
  return ParseInstallation(text.str(), installation.source);
}

std::string DescribeExtension(const RubberExtension& e) {
  char text[320];
  std::snprintf(text, sizeof text, "%s.max_depth_fraction %.3g -> %.3g (%s)", e.model_key.c_str(), e.from_fraction,
                e.to_fraction, e.why.c_str());
  return text;
}

namespace {

// DIR/rubber_extensions.txt: the original rubber's input hash, then per line
// model_key, from and to fraction, and the note.
void WriteRecord(const std::filesystem::path& file, const std::string& hash,
                 const std::vector<RubberExtension>& applied, const std::vector<std::string>& notes) {
  std::ostringstream s;
  s.precision(17);
  s << hash << "\n" << applied.size() << "\n";
  for (const RubberExtension& e : applied) s << e.model_key << " " << e.from_fraction << " " << e.to_fraction << "\n";
  for (const std::string& n : notes) s << n << "\n";
  WriteFileAtomically(file, s.str());
}

// The record's extensions and notes when it is this rubber's; else none.
bool ReadRecord(const std::filesystem::path& file, const std::string& hash, std::vector<RubberExtension>* applied,
                std::vector<std::string>* notes) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line) || line != hash) return false;
  std::size_t count = 0;
  if (!(in >> count) || count > 2) return false;
  for (std::size_t i = 0; i < count; ++i) {
    RubberExtension e;
    if (!(in >> e.model_key >> e.from_fraction >> e.to_fraction)) return false;
    applied->push_back(e);
  }
  std::getline(in, line);
  while (std::getline(in, line)) notes->push_back(line);
  return true;
}

}  // namespace

std::vector<SummaryRow> RunExtendingRubber(
    const Installation& installation,
    const std::function<std::vector<SummaryRow>(const Installation&, const std::vector<std::string>& notes)>& run_stages,
    const Log& log, const std::filesystem::path& record_file, std::vector<std::string>* notes) {
  const std::string hash = RubberStageInputHash(installation);
  std::vector<RubberExtension> failed;   // the last attempt's, when it failed: the next asks half as far
  std::vector<RubberExtension> applied;  // the extensions in `current`
  Installation current = installation;
  std::vector<std::string> recorded;
  if (ReadRecord(record_file, hash, &applied, &recorded) && !applied.empty()) {
    try {
      current = ExtendedInstallation(installation, applied);
      *notes = recorded;
      log.Info("run: starting from the rubber curves an earlier run extended (" + record_file.string() + ")");
    } catch (const InputError&) {
      applied.clear();
      current = installation;
    }
  } else {
    applied.clear();
    std::error_code ec;
    std::filesystem::remove(record_file, ec);
  }
  std::vector<SummaryRow> rows = run_stages(current, *notes);
  for (int round = 1; round <= kMaximumRubberExtensions; ++round) {
    std::vector<RubberExtension> extensions = RubberExtensionsNeeded(current, rows);
    for (RubberExtension& e : extensions)
      for (const RubberExtension& f : failed)
        if (f.model_key == e.model_key) e.to_fraction = 0.5 * (f.from_fraction + f.to_fraction);
    if (extensions.empty()) break;
    std::vector<std::string> asked = *notes;
    for (const RubberExtension& e : extensions) {
      asked.push_back("rubber curve extended (rerun " + std::to_string(round) + " of at most " +
                      std::to_string(kMaximumRubberExtensions) + "): " + DescribeExtension(e));
      log.Info("run: a passage is on the steel past a rubber curve that can go deeper; rerunning the rubber "
               "stage: " + DescribeExtension(e));
    }
    // Every extension so far, from the file (the guard there compares with the original).
    std::vector<RubberExtension> cumulative = applied;
    for (const RubberExtension& e : extensions) {
      const auto same = std::find_if(cumulative.begin(), cumulative.end(),
                                     [&](const RubberExtension& c) { return c.model_key == e.model_key; });
      if (same == cumulative.end()) cumulative.push_back(e);
      else same->to_fraction = e.to_fraction;
    }
    Installation deeper;
    try {
      deeper = ExtendedInstallation(installation, cumulative);
    } catch (const InputError& e) {
      log.Warning(std::string("run: ") + e.what() + "; the passages stay on the steel past the curves there are");
      break;
    }
    try {
      rows = run_stages(deeper, asked);
    } catch (const std::exception& e) {  // the rubber cannot go that deep: keep the curves there are
      log.Warning(std::string("run: the deeper rubber curve failed; the previous curves stay (on the steel past "
                              "them)") + (round < kMaximumRubberExtensions ? ", half as deep next" : "") + ": " +
                  e.what());
      for (const RubberExtension& x : extensions)
        notes->push_back("asked for " + DescribeExtension(x) + ": failed (" + e.what() + ")");
      failed = extensions;
      rows = run_stages(current, *notes);
      continue;
    }
    failed.clear();
    applied = cumulative;
    *notes = asked;
    WriteRecord(record_file, hash, applied, *notes);
    current = std::move(deeper);
  }
  return rows;
}

}  // namespace simchair
