// [sensitivity] (issue 29): the reference's table reads into its seven inputs;
// a malformed entry is an error naming the file, the entry and what was
// expected. (Whether a key is a number of the file and a level a valid value
// is the study's check, tests/pipeline/sensitivity_regression_test.cpp.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/installation.h"
#include "tests/core/reference_installation.h"

namespace simchair::installation_sensitivity_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::filesystem::path& kReference = testing::kReferenceInstallation;

// The reference with `table` in place of its [sensitivity] (the file's last table).
std::string WithSensitivity(const std::string& table) {
  const std::string text = testing::ReferenceInstallationText();
  return text.substr(0, text.find("\n[sensitivity]")) + "\n" + table;
}

std::string ErrorOf(const std::string& text) { return testing::InstallationErrorOf(text); }

// The reference with a [sensitivity] of the one entry `item`, its error.
std::string EntryError(const std::string& item) {
  return ErrorOf(WithSensitivity("[sensitivity]\ninputs = [ " + item + " ]\n"));
}

TEST(InstallationSensitivity, TheReferenceTableReadsIntoItsSevenInputs) {
  const Installation inst = LoadInstallation(kReference);
  ASSERT_EQ(inst.sensitivity.size(), 7u);
  const SensitivityInput& damping = inst.sensitivity[0];
  EXPECT_EQ(damping.name, "liner swing damping");
  EXPECT_EQ(damping.keys, std::vector<std::string>{"liner.swing_damping"});
  EXPECT_FALSE(damping.factor);
  EXPECT_EQ(damping.low, 500.0);
  EXPECT_EQ(damping.high, 3000.0);
  const SensitivityInput& length = inst.sensitivity[1];
  EXPECT_TRUE(length.factor);
  EXPECT_EQ(length.low, 0.5);
  EXPECT_EQ(length.high, 2.0);
  EXPECT_EQ(inst.sensitivity[4].keys.size(), 5u) << "both rubbers' c10, the insert's c01, both bulk moduli";
  EXPECT_EQ(inst.sensitivity[5].keys.size(), 2u) << "both rings' friction";
  EXPECT_EQ(inst.sensitivity[5].low, 0.3);
  const SensitivityInput& loss = inst.sensitivity[6];
  EXPECT_EQ(loss.keys.size(), 2u) << "both rubbers' loss factor (issue 27)";
  EXPECT_FALSE(loss.factor) << "absolute levels: a factor of the reference's 0.05 could not reach 0";
  EXPECT_EQ(loss.low, 0.0);
  EXPECT_EQ(loss.high, 0.2);
  EXPECT_THAT(inst.sensitivity[3].where, HasSubstr("sensitivity.inputs[3] (lift of A)"));
  // Without the table: no inputs.
  EXPECT_TRUE(ParseInstallation(WithSensitivity(""), kReference).sensitivity.empty());
}

TEST(InstallationSensitivity, MalformedEntriesAreRefusedNamingThem) {
  const std::string file = kReference.string() + ": ";
  EXPECT_THAT(ErrorOf(WithSensitivity("[sensitivity]\ninputs = []\n")),
              HasSubstr(file + "sensitivity.inputs: got an empty array"));
  EXPECT_THAT(ErrorOf(WithSensitivity("[sensitivity]\ninputs = [ { low = 1.0, high = 2.0 } ]\n")),
              HasSubstr(file + "sensitivity.inputs[0].key: expected either key = \"dotted.key\" or keys ="));
  EXPECT_THAT(ErrorOf(WithSensitivity("[sensitivity]\ninputs = [ { key = \"liner.swing_damping\", low = 1.0, "
                                      "high = 2.0, factor = [0.5, 2.0] } ]\n")),
              HasSubstr("sensitivity.inputs[0].low: expected either low and high"));
  EXPECT_THAT(EntryError("{ key = \"liner.swing_damping\", factor = [2.0, 0.5] }"),
              AllOf(HasSubstr("sensitivity.inputs[0].factor: low 2 > high 0.5 for liner.swing_damping"),
                    HasSubstr("expected low <= high")));
  EXPECT_THAT(EntryError("{ key = \"liner.swing_damping\", factor = [-1.0, 2.0] }"),
              HasSubstr("sensitivity.inputs[0].factor[0]: got -1, expected a positive number"));
  EXPECT_THAT(EntryError("{ key = \"liner.swing_damping\", low = \"a\", high = 2.0 }"),
              HasSubstr("sensitivity.inputs[0].low: got"));
  EXPECT_THAT(ErrorOf(WithSensitivity("[sensitivity]\ninputs = [ { key = \"liner.swing_damping\", factor = [0.5, 2.0] }, "
                                      "{ key = \"liner.swing_damping\", low = 1.0, high = 2.0 } ]\n")),
              HasSubstr("sensitivity.inputs[1]: key liner.swing_damping is varied twice"));
  EXPECT_THAT(EntryError("{ key = \"liner.swing_damping\", lo = 1.0, high = 2.0 }"),
              HasSubstr("sensitivity.inputs[0]"));
  EXPECT_THAT(ErrorOf(WithSensitivity("[sensitivity]\ninput = []\n")),
              AllOf(HasSubstr("sensitivity.input: unknown key"), HasSubstr("did you mean 'inputs'?")));
}

}  // namespace
}  // namespace simchair::installation_sensitivity_test
