#include "core/canonical_text.h"

#include <cstdio>

#include "core/content_hash.h"

namespace simchair {

std::string LeafText(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string LeafText(int value) { return std::to_string(value); }

std::string LeafText(bool value) { return value ? "true" : "false"; }

// Quoted, so that "a\nb=c" cannot pass for two leaves.
std::string LeafText(const std::string& value) {
  std::string text = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') text += '\\';
    if (c == '\n') {
      text += "\\n";
      continue;
    }
    text += c;
  }
  return text + "\"";
}

std::string LeafText(const std::filesystem::path& file) {
  if (file.empty()) return "none";
  if (!std::filesystem::exists(file)) return "absent " + file.filename().string();
  return "contents " + ContentHash().AddFile(file).Hex();
}

}  // namespace simchair
