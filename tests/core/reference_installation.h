// What the installation reader's tests share (tests/core/installation_*_test.cpp):
// the bundled reference file, its text, and the message of the InputError that
// parsing an edited text raises.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"
#include "core/installation.h"

namespace simchair::testing {

inline const std::filesystem::path kReferenceInstallation =
    std::filesystem::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";

inline std::string ReferenceInstallationText() {
  std::ifstream in(kReferenceInstallation);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The message of the InputError that parsing `text` (as if it were the
// reference file) raises; a test failure if it parses.
inline std::string InstallationErrorOf(const std::string& text) {
  try {
    ParseInstallation(text, kReferenceInstallation);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

}  // namespace simchair::testing
