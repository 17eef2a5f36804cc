// The spring-table format: round trip, metadata, and an error naming file,
// line and column for every malformed input.
#include "core/spring_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>

#include "core/error.h"

namespace simchair::spring_table_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text, const TableReadOptions& options = {}) {
  try {
    ParseSpringTable(text, "k.csv", options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

TEST(SpringTable, RoundTripIsExact) {
  SpringTable table;
  table.columns = {"phi_rad", "M_Nm"};
  table.values.resize(3, 2);
  table.values << -0.1, 1.0 / 3.0, 0.0, 0.0, 0.2, -2.5e7;
  table.metadata = NewTableMetadata("simchair test", "0123456789abcdef");
  table.metadata.entries.push_back({"note", "steel taken as rigid"});
  const auto dir = std::filesystem::temp_directory_path() / "simchair_table_test";
  WriteSpringTable(dir / "t.csv", table);
  const SpringTable back = ReadSpringTable(dir / "t.csv", {{"phi_rad", "M_Nm"}});
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.values, table.values);  // shortest round-trip formatting: bit-exact
  EXPECT_EQ(back.metadata.producer, "simchair test");
  EXPECT_EQ(back.metadata.input_hash, "0123456789abcdef");
  EXPECT_FALSE(back.metadata.version.empty());
  ASSERT_NE(back.metadata.Find("note"), nullptr);
  EXPECT_EQ(*back.metadata.Find("note"), "steel taken as rigid");
  // No temporary file is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(SpringTable, ErrorsNameFileLineAndColumn) {
  EXPECT_THAT(ErrorOf("# producer: x\nphi_rad,M_Nm\n0,1\n0.1,abc\n"),
              AllOf(HasSubstr("k.csv:4:2"), HasSubstr("M_Nm"), HasSubstr("'abc'"), HasSubstr("expected a number")));
  EXPECT_THAT(ErrorOf("phi_rad,M_Nm\n0,1\n0.1,nan\n"), AllOf(HasSubstr("k.csv:3:2"), HasSubstr("finite")));
  EXPECT_THAT(ErrorOf("phi_rad,M_Nm\n0,1\n0,2\n"),
              AllOf(HasSubstr("k.csv:3:1"), HasSubstr("phi_rad"), HasSubstr("strictly increasing")));
  EXPECT_THAT(ErrorOf("phi_rad,M_Nm\n0,1\n"), AllOf(HasSubstr("k.csv"), HasSubstr("1 data rows"), HasSubstr("at least 2")));
  EXPECT_THAT(ErrorOf("phi_rad,M_Nm\n0,1\n1,2\n", {{"phi_rad", "F_N"}}),
              AllOf(HasSubstr("k.csv"), HasSubstr("'F_N'"), HasSubstr("phi_rad,M_Nm")));
  EXPECT_THAT(ErrorOf("phi_rad,M_Nm\n0,1,3\n1,2\n"), AllOf(HasSubstr("k.csv:2"), HasSubstr("3 cells, expected 2")));
  EXPECT_THAT(ErrorOf("phi,M_Nm\n0,1\n1,2\n"), AllOf(HasSubstr("k.csv:1:1"), HasSubstr("unit")));
  EXPECT_THAT(ErrorOf(""), HasSubstr("no header"));
}

TEST(SpringTable, GridLayoutIsValidated) {
  TableReadOptions grid;
  grid.layout = TableLayout::kGrid;
  const SpringTable ok = ParseSpringTable("a_m,b_m,F_N\n0,0,1\n0,1,2\n1,0,3\n1,1,4\n", "g.csv", grid);
  EXPECT_EQ(ok.values.rows(), 4);
  EXPECT_THAT(ErrorOf("a_m,b_m,F_N\n0,0,1\n0,1,2\n1,0,3\n1,2,4\n", grid), HasSubstr("not a full grid"));
  EXPECT_THAT(ErrorOf("a_m,b_m,F_N\n0,0,1\n0,0,2\n", grid), AllOf(HasSubstr("k.csv:3:2"), HasSubstr("b_m")));
  EXPECT_THAT(ErrorOf("a_m,b_m,F_N\n1,0,1\n1,1,2\n0,0,3\n0,1,4\n", grid), AllOf(HasSubstr("k.csv:4:1")));
}

TEST(SpringTable, WriterRefusesNonFiniteValues) {
  SpringTable table;
  table.columns = {"x_m", "F_N"};
  table.values.resize(2, 2);
  table.values << 0, 1, 1, std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(FormatSpringTable(table), std::logic_error);
}

}  // namespace
}  // namespace simchair::spring_table_test

namespace simchair::spring_table_test {
namespace {
// Found by the spring-table fuzzer: a one-column grid table read past its row.
TEST(SpringTable, GridWithTooFewColumnsIsAnErrorNotAnOverflow) {
  TableReadOptions grid;
  grid.layout = TableLayout::kGrid;
  EXPECT_THAT(ErrorOf("a_m\n0\n0\n", grid), HasSubstr("two argument columns"));
}
}  // namespace
}  // namespace simchair::spring_table_test

namespace simchair::spring_table_test {
namespace {
// FormatSpringTable(table, significant_digits): fewer digits for time series;
// the default stays the bit-exact shortest round trip.
// The hand-written formatter (1..12 digits) writes the very text of printf's
// %.<d>g: random magnitudes 1e-30 .. 1e30, both signs, values with trailing
// zeros and integers, over every digit count. Skipped: values within 2e-4 of
// a rounding tie in the last digit, where the formatter's one rounded product
// may round the other way (its documented limit).
TEST(SpringTable, SignificantDigitsTextEqualsPrintf) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0), exponent(-30.0, 30.0);
  std::vector<double> values = {0.5, 1000.0, 120.0, 1.0, -7.0, 1e-5, 1.25e-5, 123456789.0, 1e11, 99.99, 0.1,
                                2.5e-6, 9.9999999e8};
  for (int i = 0; i < 4000; ++i) values.push_back(mantissa(random) * std::pow(10.0, std::floor(exponent(random))));
  for (int i = 0; i < 500; ++i) values.push_back(std::round(mantissa(random) * 1e4));  // integers
  SpringTable table;
  table.columns = {"x"};
  table.values.resize(static_cast<Eigen::Index>(values.size()), 1);
  for (size_t i = 0; i < values.size(); ++i) table.values(static_cast<Eigen::Index>(i), 0) = values[i];
  table.metadata = NewTableMetadata("simchair test", "0");
  int compared = 0;
  for (int digits = 1; digits <= 12; ++digits) {
    std::istringstream text(FormatSpringTable(table, digits));
    std::string line;
    while (std::getline(text, line) && line != "x") {
    }
    for (const double v : values) {
      ASSERT_TRUE(std::getline(text, line));
      const long double a = std::fabs(static_cast<long double>(v));
      if (a == 0) continue;
      const int e10 = static_cast<int>(std::floor(std::log10(a)));
      const long double scaled = a * std::pow(10.0L, digits - 1 - e10);
      if (std::fabs(scaled - std::floor(scaled) - 0.5L) < 2e-4L) continue;
      char reference[64];
      std::snprintf(reference, sizeof(reference), "%.*g", digits, v);
      EXPECT_EQ(line, reference) << digits << " digits";
      ++compared;
    }
  }
  EXPECT_GT(compared, 12 * 4000);
}

TEST(SpringTable, SignificantDigitsBoundTheRelativeError) {
  SpringTable table;
  table.columns = {"t_s", "M_Nm"};
  const int n = 200;
  table.values.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    table.values(i, 0) = 1e-3 * i;
    table.values(i, 1) = std::exp(0.37 * i - 30.0) * (i % 2 ? -1.0 : 1.0) / 3.0;  // 1e-14 .. 1e17, both signs
  }
  table.metadata = NewTableMetadata("simchair test", "0");
  const TableReadOptions free_layout{{"t_s", "M_Nm"}, TableLayout::kFree};
  const SpringTable exact = ParseSpringTable(FormatSpringTable(table), "exact.csv", free_layout);
  EXPECT_EQ(exact.values, table.values);
  EXPECT_EQ(FormatSpringTable(table), FormatSpringTable(table, kRoundTripDigits));
  const SpringTable full = ParseSpringTable(FormatSpringTable(table, 17), "17.csv", free_layout);
  EXPECT_EQ(full.values, table.values);  // 17 digits always round-trip
  for (const int digits : {1, 3, 9, 12, 13, 16}) {  // hand-written path up to 12, to_chars above
    const std::string text = FormatSpringTable(table, digits);
    const SpringTable back = ParseSpringTable(text, "short.csv", free_layout);
    // Rounding to d significant digits: |error| <= 0.5 * 10^(1-d) * |x| (+ the
    // double's own rounding; no value of this table is near a tie).
    const double bound = 0.5 * std::pow(10.0, 1 - digits) + 4e-16;
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 2; ++c)
        EXPECT_LE(std::abs(back.values(i, c) - table.values(i, c)), bound * std::abs(table.values(i, c)))
            << digits << " digits, row " << i << " column " << c;
    if (digits <= 12) {
      EXPECT_LT(text.size(), FormatSpringTable(table).size());
    }
    // The same number as printf's %.<d>g.
    for (int i = 0; i < n; ++i) {
      char reference[64];
      std::snprintf(reference, sizeof(reference), "%.*g", digits, table.values(i, 1));
      EXPECT_NEAR(back.values(i, 1), std::strtod(reference, nullptr), 4e-16 * std::abs(table.values(i, 1)))
          << "row " << i << ": printf gives " << reference;
    }
  }
  // One value spelled out: 1/3 at 9 digits.
  table.values.resize(2, 2);
  table.values << 0.0, 1.0 / 3.0, 1.0, -2.5e7;
  EXPECT_THAT(FormatSpringTable(table, 9), HasSubstr("\n0,0.333333333\n1,-25000000\n"));  // as %.9g
  table.values << 1e-7 / 3.0, 999999999.6, 123456.0, 1.5e22;
  EXPECT_THAT(FormatSpringTable(table, 9), HasSubstr("\n3.33333333e-08,1e+09\n123456,1.5e+22\n"));
  EXPECT_THAT(FormatSpringTable(table, 16), HasSubstr("\n3.333333333333333e-08,999999999.6\n"));  // to_chars path
  EXPECT_THROW(FormatSpringTable(table, 18), std::logic_error);
  EXPECT_THROW(FormatSpringTable(table, -1), std::logic_error);
}
}  // namespace
}  // namespace simchair::spring_table_test
