// The installation as Python holds it (issue 31): the file's TOML document,
// edited key by key, beside the Installation the reader makes of it. Setting
// a key edits a copy of the document and reads it again with the
// installation reader (core/installation.h), which checks every table with
// the parameter types' own checks (core/parameter_checks.h) and the checks
// across tables, then with the checks `simchair check` adds that need a
// later layer (pipeline/input_checks.h: the ring's section designations, the
// pull-test files): a value is accepted or refused exactly as in a file, with
// the same message, and the typed values -- what every stage's inputs
// value and input hash are cut from (stages/stage_inputs.h) -- are the ones
// a file with that value gives.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <toml++/toml.h>

#include "core/installation.h"

namespace simchair::python {

class InstallationHandle {
 public:
  // LoadInstallation's checks and messages (core/installation.h).
  static InstallationHandle Load(const std::filesystem::path& file);

  // The file's value at a dotted key ("hold_down_ring.insert_radius",
  // "load_cases[0].phi0_deg": an index counts elements from 0), or nullptr.
  const toml::node* Find(const std::string& key) const;
  // A copy with `key` set to `value` (a new key in an existing table is
  // added, as the sweep does), read again: the reader's InputError when it
  // refuses the result. The table the key sits in must exist.
  InstallationHandle With(const std::string& key, const toml::node& value) const;

  // The document as TOML, with the file keys' relative paths made absolute
  // (stages/all_stages.h InputFileKeys), so that it reads the same anywhere.
  std::string Text() const;
  // Text() into `file`, atomically (core/atomic_file.h).
  void Save(const std::filesystem::path& file) const;

  const Installation& installation() const { return *installation_; }
  std::shared_ptr<const Installation> shared_installation() const { return installation_; }
  const std::filesystem::path& source() const { return source_; }
  bool edited() const { return edited_; }

  // The input hash of every stage (the declared-input hashes of `simchair
  // run`), the per-load-case simulate stage as "simulate/lc<N>" at
  // rope.speed with the tables of `tables_dir` (their contents are in the
  // hash; absent ones by name).
  std::map<std::string, std::string> StageHashes(const std::filesystem::path& tables_dir) const;

 private:
  std::filesystem::path source_;  // absolute: relative paths resolve from its folder
  std::shared_ptr<const toml::table> document_;
  std::shared_ptr<const Installation> installation_;
  bool edited_ = false;
};

}  // namespace simchair::python
