// The canonical text of a parameter value (issue 28): one line
// "key=value" per leaf, walked through the field lists of
// core/parameter_fields.h, so that a value's text -- and a stage's input hash
// made from it -- changes exactly when one of its fields does. Doubles are
// written with 17 significant digits (%.17g: the bits round-trip), Eigen
// vectors and matrices element by element ("key[i]", column-major), a
// std::vector element by element after its size ("key#=n", "key[i]..."), an
// absent std::optional as "none", enums by the names the file gives them, a
// path by the contents of the file it names (a sweep or a copied directory
// moves the file, not its contents).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/parameter_fields.h"

namespace simchair {

namespace canonical_text_detail {
inline std::string Join(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}
template <class T> struct IsVector : std::false_type {};
template <class T, class A> struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T> struct IsPair : std::false_type {};
template <class A, class B> struct IsPair<std::pair<A, B>> : std::true_type {};
}  // namespace canonical_text_detail

// Calls leaf(key, value) for every leaf of `value` (a double, int, bool,
// string, enum, path or std::optional of one), keys dotted from `prefix`.
// Structs with a field list are walked field by field; vectors, pairs and
// Eigen matrices element by element; `sequence(key, vector&)` is called for
// each std::vector before its elements (its size is part of the value).
template <class T, class Leaf, class Sequence>
void ForEachLeaf(T& value, const std::string& prefix, Leaf&& leaf, Sequence&& sequence) {
  using U = std::remove_const_t<T>;
  using namespace canonical_text_detail;
  if constexpr (HasFields<U>) {
    VisitFields(value, [&](const char* key, auto& field) { ForEachLeaf(field, Join(prefix, key), leaf, sequence); });
  } else if constexpr (IsVector<U>::value) {
    sequence(prefix, value);
    for (std::size_t i = 0; i < value.size(); ++i)
      ForEachLeaf(value[i], prefix + "[" + std::to_string(i) + "]", leaf, sequence);
  } else if constexpr (IsPair<U>::value) {
    ForEachLeaf(value.first, prefix + "[0]", leaf, sequence);
    ForEachLeaf(value.second, prefix + "[1]", leaf, sequence);
  } else if constexpr (std::is_base_of_v<Eigen::DenseBase<U>, U>) {
    for (Eigen::Index i = 0; i < value.size(); ++i)
      ForEachLeaf(value.data()[i], prefix + "[" + std::to_string(i) + "]", leaf, sequence);
  } else {
    leaf(prefix, value);
  }
}

// The text of one leaf (what CanonicalText writes after "key=").
std::string LeafText(double value);
std::string LeafText(int value);
std::string LeafText(bool value);
std::string LeafText(const std::string& value);
std::string LeafText(const std::filesystem::path& file);  // "contents <hash>", or "absent <file name>"
template <class E>
  requires std::is_enum_v<E>
std::string LeafText(E value) {
  return EnumName(value);
}
template <class T>
std::string LeafText(const std::optional<T>& value) {
  return value ? LeafText(*value) : std::string("none");
}

template <class T>
std::string CanonicalText(const T& value, const std::string& prefix = "") {
  std::string text;
  ForEachLeaf(
      value, prefix, [&](const std::string& key, const auto& leaf) { text += key + "=" + LeafText(leaf) + "\n"; },
      [&](const std::string& key, const auto& vector) { text += key + "#=" + std::to_string(vector.size()) + "\n"; });
  return text;
}

}  // namespace simchair
