// [sensitivity] of the installation file (an extension table, read by
// core/installation.cpp's Read last): the inputs `simchair sensitivity`
// varies one at a time (docs/sensitivity.md).
//
//   [sensitivity]
//   inputs = [
//     { key = "liner.swing_damping", low = 500.0, high = 3000.0 },       # absolute, the key's unit
//     { key = "hold_down_ring.contact_length", factor = [0.5, 2.0] },    # factors on the file's value
//     # several keys varied together (an inline table is one line in TOML 1.0):
//     { name = "hold-down rubber G", keys = ["rubbers.hold_down_rubber.c10", "rubbers.hold_down_rubber.c01"], factor = [0.8, 1.2] },
//   ]
#include <cmath>
#include <set>

#include "core/installation_sections.h"

namespace simchair::installation_toml {
namespace {

std::vector<std::string> EntryKeys(TableReader& e) {
  std::vector<std::string> keys;
  if (e.Has("key") == e.Has("keys")) e.Fail("key", "expected either key = \"dotted.key\" or keys = [\"a.b\", ...]");
  if (e.Has("key")) {
    keys.push_back(e.String("key"));
  } else {
    const toml::array& array = e.Array("keys");
    for (std::size_t i = 0; i < array.size(); ++i) {
      const auto key = array[i].value_exact<std::string>();
      if (!key) e.Fail("keys[" + std::to_string(i) + "]", "got " + Describe(array[i]) + ", expected a dotted key");
      keys.push_back(*key);
    }
  }
  for (const std::string& key : keys)
    if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
      e.Fail(e.Has("key") ? "key" : "keys", "got '" + key + "', expected a dotted installation key, e.g. liner.swing_damping");
  if (keys.empty()) e.Fail("keys", "got an empty array, expected at least one dotted key");
  return keys;
}

SensitivityInput ReadEntry(TableReader& e, const std::string& where) {
  SensitivityInput input;
  input.keys = EntryKeys(e);
  input.name = e.Has("name") ? e.String("name") : input.keys.front();
  input.where = where + " (" + input.name + ")";
  const bool absolute = e.Has("low") || e.Has("high");
  if (absolute == e.Has("factor"))
    e.Fail("low", "expected either low and high (absolute values, the key's unit) or factor = [low, high]");
  if (absolute) {
    input.low = e.Number("low");
    input.high = e.Number("high");
  } else {
    const std::vector<double> f = e.Numbers("factor", Sign::kPositive, 2);
    if (f.size() != 2) e.Fail("factor", "got " + std::to_string(f.size()) + " values, expected [low, high]");
    input.low = f[0];
    input.high = f[1];
    input.factor = true;
  }
  if (!(input.low <= input.high))
    e.Fail(absolute ? "low" : "factor", "low " + Format(input.low) + " > high " + Format(input.high) + " for " +
                                            input.name + ", expected low <= high");
  e.Finish();
  return input;
}

}  // namespace

std::vector<SensitivityInput> ReadSensitivity(TableReader r) {
  std::vector<SensitivityInput> inputs;
  const toml::array& array = r.Array("inputs");
  if (array.empty()) r.Fail("inputs", "got an empty array, expected { key, low, high } or { key, factor } items");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string item = "inputs[" + std::to_string(i) + "]";
    if (!array[i].is_table())
      r.Fail(item, "got " + Describe(array[i]) + ", expected { key = \"dotted.key\", low = .., high = .. }");
    TableReader e(*array[i].as_table(), "sensitivity." + item, r.file());
    inputs.push_back(ReadEntry(e, r.file() + ": sensitivity." + item));
    for (const std::string& key : inputs.back().keys)
      if (!seen.insert(key).second) r.Fail(item, "key " + key + " is varied twice; expected each key in one input");
  }
  r.Finish();
  return inputs;
}

}  // namespace simchair::installation_toml
