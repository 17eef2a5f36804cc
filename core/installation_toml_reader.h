// Internal to core (core/installation.cpp, core/installation_sections.cpp):
// the strict reader of one TOML table. Every key is consumed through a
// TableReader that knows its dotted key path, so that an error can name the
// file, the key, the value and what was expected; keys left unconsumed at the
// end of a table are unknown keys, named with the nearest known one.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/error.h"

namespace simchair::installation_toml {

inline std::string Describe(const toml::node& node) {
  std::ostringstream os;
  switch (node.type()) {
    case toml::node_type::string: os << "the string \"" << *node.value<std::string>() << "\""; break;
    case toml::node_type::integer: os << *node.value<int64_t>(); break;
    case toml::node_type::floating_point: os << *node.value<double>(); break;
    case toml::node_type::boolean: os << (*node.value<bool>() ? "true" : "false"); break;
    case toml::node_type::array: os << "an array"; break;
    case toml::node_type::table: os << "a table"; break;
    default: os << "a date/time"; break;
  }
  return os.str();
}

inline std::string Format(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

enum class Sign { kAny, kPositive, kNonNegative, kNegative };

// Edits (insert, delete, substitute, swap two neighbours) between a and b.
inline std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The candidate nearest to `key` if it is close enough to be a misspelling
// of it (at most a third of the longer name edited), else "".
inline std::string NearestKey(const std::string& key, const std::set<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    const std::size_t distance = EditDistance(key, c);
    if (distance * 3 <= std::max(key.size(), c.size()) && (best.empty() || distance < best_distance)) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file)
      : table_(table), path_(std::move(path)), file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw InputError(file_ + ": " + KeyPath(key) + ": " + message);
  }
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }
  // Every key the program asks for, present or not (optional keys through
  // Has), is a known key of this table: the unknown ones are what is left.
  bool Has(const std::string& key) const {
    known_.insert(key);
    return table_.contains(key);
  }

  const toml::node& Node(const std::string& key) {
    known_.insert(key);
    const toml::node* node = table_.get(key);
    if (node == nullptr) {
      // A key of the file that nobody has read and that is near the missing
      // one is most likely it, misspelled: name that.
      std::set<std::string> unread;
      for (const auto& [k, _] : table_)
        if (!known_.count(std::string(k.str()))) unread.insert(std::string(k.str()));
      const std::string misspelled = NearestKey(key, unread);
      if (!misspelled.empty())
        Fail(misspelled, "unknown key (value " + Describe(*table_.get(misspelled)) + "); did you mean '" + key +
                             "'? ('" + key + "' is missing)");
      Fail(key, "missing key");
    }
    used_.insert(key);
    return *node;
  }

  double Number(const std::string& key, Sign sign = Sign::kAny) {
    return CheckedNumber(Node(key), key, sign);
  }
  double NumberOr(const std::string& key, double fallback, Sign sign = Sign::kAny) {
    return Has(key) ? Number(key, sign) : fallback;
  }
  double CheckedNumber(const toml::node& node, const std::string& key, Sign sign) const {
    double value = 0.0;
    if (auto i = node.value_exact<int64_t>()) value = static_cast<double>(*i);
    else if (auto d = node.value_exact<double>()) value = *d;
    else Fail(key, "got " + Describe(node) + ", expected a number");
    if (!std::isfinite(value)) Fail(key, "got " + Format(value) + ", expected a finite number");
    switch (sign) {
      case Sign::kPositive:
        if (!(value > 0)) Fail(key, "got " + Format(value) + ", expected a positive number");
        break;
      case Sign::kNonNegative:
        if (value < 0) Fail(key, "got " + Format(value) + ", expected a number >= 0");
        break;
      case Sign::kNegative:
        if (!(value < 0)) Fail(key, "got " + Format(value) + ", expected a negative number");
        break;
      case Sign::kAny: break;
    }
    return value;
  }

  int Integer(const std::string& key, int minimum, int maximum) {
    const toml::node& node = Node(key);
    const auto value = node.value_exact<int64_t>();
    if (!value) Fail(key, "got " + Describe(node) + ", expected an integer");
    if (*value < minimum || *value > maximum)
      Fail(key, "got " + std::to_string(*value) + ", expected an integer in " + std::to_string(minimum) +
                    ".." + std::to_string(maximum));
    return static_cast<int>(*value);
  }
  int IntegerOr(const std::string& key, int fallback, int minimum, int maximum) {
    return Has(key) ? Integer(key, minimum, maximum) : fallback;
  }

  std::string String(const std::string& key) {
    const toml::node& node = Node(key);
    const auto value = node.value_exact<std::string>();
    if (!value) Fail(key, "got " + Describe(node) + ", expected a string");
    return *value;
  }

  const toml::array& Array(const std::string& key) {
    const toml::node& node = Node(key);
    if (!node.is_array()) Fail(key, "got " + Describe(node) + ", expected an array");
    return *node.as_array();
  }

  std::vector<double> Numbers(const std::string& key, Sign sign, std::size_t minimum_count) {
    const toml::array& array = Array(key);
    if (array.size() < minimum_count)
      Fail(key, "got " + std::to_string(array.size()) + " values, expected at least " +
                    std::to_string(minimum_count));
    std::vector<double> values;
    for (std::size_t i = 0; i < array.size(); ++i)
      values.push_back(CheckedNumber(array[i], key + "[" + std::to_string(i) + "]", sign));
    return values;
  }

  Eigen::Vector3d Vector3(const std::string& key, Sign sign = Sign::kAny) {
    const toml::array& array = Array(key);
    if (array.size() != 3)
      Fail(key, "got " + std::to_string(array.size()) + " values, expected 3 ([x, y, z])");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = CheckedNumber(array[i], key + "[" + std::to_string(i) + "]", sign);
    return v;
  }

  // Principal moments of inertia [I_xx, I_yy, I_zz] (kg m^2): positive and
  // satisfying the triangle inequality, else no rigid body has them.
  Eigen::Matrix3d PrincipalInertia(const std::string& key) {
    const Eigen::Vector3d I = Vector3(key);
    for (int i = 0; i < 3; ++i) {
      const double others = I((i + 1) % 3) + I((i + 2) % 3);
      if (!(I(i) > 0) || I(i) > others * (1.0 + 1e-12))
        Fail(key, "got [" + Format(I(0)) + ", " + Format(I(1)) + ", " + Format(I(2)) +
                      "], expected the principal moments of a physical body (kg m^2): each positive and "
                      "none larger than the sum of the other two");
    }
    return I.asDiagonal();
  }

  TableReader Sub(const std::string& key) {
    const toml::node& node = Node(key);
    if (!node.is_table()) Fail(key, "got " + Describe(node) + ", expected a table");
    return TableReader(*node.as_table(), KeyPath(key), file_);
  }
  std::optional<TableReader> OptionalSub(const std::string& key) {
    if (!Has(key)) return std::nullopt;
    return Sub(key);
  }

  // Unknown keys: everything present that nobody asked for.
  void Finish() const {
    for (const auto& [key, node] : table_) {
      const std::string name(key.str());
      if (!used_.count(name)) {
        const std::string nearest = NearestKey(name, known_);
        std::string known;
        for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
        Fail(name, "unknown key (value " + Describe(node) + ")" +
                       (nearest.empty() ? std::string() : "; did you mean '" + nearest + "'?") +
                       (known.empty() ? std::string("; this table takes no keys") : "; the keys here: " + known));
      }
    }
  }

 private:
  const toml::table& table_;
  mutable std::set<std::string> known_;  // asked for (Has, Node): present or optional
  std::string path_;
  std::string file_;
  std::set<std::string> used_;
};

}  // namespace simchair::installation_toml
