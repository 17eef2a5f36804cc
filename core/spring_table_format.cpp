// FormatSpringTable and WriteSpringTable (spring_table.h): the writer's half
// of the table format, with the fast %.<d>g formatting of the time series.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/spring_table.h"

namespace simchair {
namespace {

// |v| 10^k rounded to an integer n of `digits` digits, and the decimal
// exponent e10 of its first digit: |v| ~ n 10^(e10 + 1 - digits).
struct ScaledDigits {
  std::uint64_t n = 0;
  int e10 = 0;
};

// The digits of v > 0: the integer nearest to v 10^k, computed as one
// correctly rounded product with an exact power of ten (why that is close
// enough: FormatSignificantDigits). False for a subnormal v or v 10^k outside
// 10^+-22.
bool ScaleToDigits(double v, int digits, ScaledDigits* scaled_digits) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const int biased_exponent = static_cast<int>((std::bit_cast<std::uint64_t>(v) >> 52) & 0x7ff);
  if (biased_exponent == 0) return false;  // subnormal
  // floor(log10(2) (biased_exponent - 1023)), may be one low; 78913 / 2^18
  // is log10(2) to 6e-8, exact for these exponents (no libm call).
  int e10 = ((biased_exponent - 1023) * 78913) >> 18;
  auto scaled = [&](int e) {
    const int k = digits - 1 - e;  // v 10^k has `digits` digits before the point
    return k >= 0 ? v * kPow10[k] : v / kPow10[-k];
  };
  if (digits - 1 - e10 > 22 || digits - 1 - e10 < -22) return false;
  const double upper = kPow10[digits];
  double x = scaled(e10);
  if (x >= upper - 0.5) {
    ++e10;
    if (digits - 1 - e10 < -22) return false;
    x = scaled(e10);
  }
  // nearbyint for 0 <= x < 2^52 (round half to even), without a libm call.
  constexpr double kTwoTo52 = 4503599627370496.0;
  std::uint64_t n = static_cast<std::uint64_t>((x + kTwoTo52) - kTwoTo52);
  if (n >= static_cast<std::uint64_t>(upper)) {  // rounded up to 10^digits
    n /= 10;
    ++e10;
  }
  scaled_digits->n = n;
  scaled_digits->e10 = e10;
  return true;
}

// The digits of n (`digits` of them, leading ones not zero) into d[0..last]
// with the trailing zeros dropped, as %g does: returns last. Two digits at a
// time from a table of pairs, the costly part being the divisions.
int SpellDigits(std::uint64_t n, int digits, char* d) {
  static constexpr char kDigitPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  int last = digits - 1;
  while (last > 0 && n % 10 == 0) {
    n /= 10;
    --last;
  }
  for (int i = last; i > 0; i -= 2) {
    const auto pair = static_cast<unsigned>(n % 100);
    n /= 100;
    d[i - 1] = kDigitPairs[2 * pair];
    d[i] = kDigitPairs[2 * pair + 1];
  }
  if (last % 2 == 0) d[0] = static_cast<char>('0' + n);
  return last;
}

// d[from..to] to out; returns the end.
char* CopyDigits(char* out, const char* d, int from, int to) {
  std::memcpy(out, d + from, static_cast<std::size_t>(to - from + 1));
  return out + (to - from + 1);
}

// d[0..last] in fixed notation with the first digit at 10^e10 (-4 <= e10).
char* WriteFixed(char* out, const char* d, int last, int e10) {
  if (e10 < 0) {
    *out++ = '0';
    *out++ = '.';
    for (int i = 0; i < -e10 - 1; ++i) *out++ = '0';
    return CopyDigits(out, d, 0, last);
  }
  if (last > e10) {
    out = CopyDigits(out, d, 0, e10);
    *out++ = '.';
    return CopyDigits(out, d, e10 + 1, last);
  }
  out = CopyDigits(out, d, 0, last);
  for (int i = last; i < e10; ++i) *out++ = '0';
  return out;
}

// d[0..last] as d.ddde+XX, at least two exponent digits as %g.
char* WriteScientific(char* out, const char* d, int last, int e10) {
  *out++ = d[0];
  if (last > 0) {
    *out++ = '.';
    out = CopyDigits(out, d, 1, last);
  }
  *out++ = 'e';
  *out++ = e10 < 0 ? '-' : '+';
  const int a = e10 < 0 ? -e10 : e10;
  if (a >= 100) *out++ = static_cast<char>('0' + a / 100);
  *out++ = static_cast<char>('0' + (a / 10) % 10);
  *out++ = static_cast<char>('0' + a % 10);
  return out;
}

// v (finite) at `digits` (1..12) significant digits, written like %.<digits>g
// ("0.333333333", "-2.5e+07"): the digits are the integer nearest to
// |v| 10^k, computed as one correctly rounded product with an exact power of
// ten. |v| 10^k < 10^12 carries an error below 1.2e-4, so the digits are
// %g's except within 1.2e-4 of a tie. Written by hand, digit pairs from a
// table, straight into the caller's buffer (at least 24 chars): a 1 ms time
// series is ~435 000 numbers, and to_chars with a precision is slower than
// the shortest round trip. nullptr for what it does not cover (subnormals,
// |v| 10^k outside 10^+-22): the caller falls back to to_chars.
char* FormatSignificantDigits(char* out, double v, int digits) {
  if (v == 0.0) {
    *out++ = '0';
    return out;
  }
  if (v < 0.0) {
    *out++ = '-';
    v = -v;
  }
  ScaledDigits scaled;
  if (!ScaleToDigits(v, digits, &scaled)) return nullptr;
  char d[24];
  const int last = SpellDigits(scaled.n, digits, d);
  // Fixed notation for the exponents %g writes that way (-4 .. digits-1).
  if (scaled.e10 >= -4 && scaled.e10 < digits) return WriteFixed(out, d, last, scaled.e10);
  return WriteScientific(out, d, last, scaled.e10);
}

}  // namespace

std::string FormatSpringTable(const SpringTable& table, int significant_digits) {
  if (static_cast<Eigen::Index>(table.columns.size()) != table.values.cols())
    throw std::logic_error("FormatSpringTable: column names do not match the value matrix");
  if (significant_digits < 0 || significant_digits > 17)
    throw std::logic_error("FormatSpringTable: significant_digits = " + std::to_string(significant_digits) +
                           ", expected 1..17 or kRoundTripDigits");
  std::string os;
  os += "# simchair table\n";
  os += "# producer: " + table.metadata.producer + "\n";
  os += "# version: " + table.metadata.version + "\n";
  os += "# input_hash: " + table.metadata.input_hash + "\n";
  for (const auto& [key, value] : table.metadata.entries)
    if (key != "rows") os += "# " + key + ": " + value + "\n";
  os += "# rows: " + std::to_string(table.values.rows()) + "\n";
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c) os += ',';
    os += table.columns[c];
  }
  os += '\n';
  // Formatted row by row into a small buffer that stays in cache and appended
  // to one reserved string: a time series is several MB, and growth copies,
  // an append per number or touching a worst-case-sized buffer (every fresh
  // page is a fault) cost more than the formatting.
  constexpr std::size_t kMaxValueChars = 24 + 1;  // "-1.2345678901234567e-308" and a separator
  const std::size_t row_chars = static_cast<std::size_t>(table.values.cols()) * kMaxValueChars + 1;
  const int typical = significant_digits == kRoundTripDigits ? 24 : significant_digits + 8;
  os.reserve(os.size() + static_cast<std::size_t>(table.values.size()) * static_cast<std::size_t>(typical + 1));
  std::vector<char> chunk(std::max<std::size_t>(row_chars, 1 << 16));
  char* const chunk_end = chunk.data() + chunk.size();
  char* p = chunk.data();
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    if (static_cast<std::size_t>(chunk_end - p) < row_chars) {
      os.append(chunk.data(), static_cast<std::size_t>(p - chunk.data()));
      p = chunk.data();
    }
    for (Eigen::Index c = 0; c < table.values.cols(); ++c) {
      const double v = table.values(r, c);
      if (!std::isfinite(v))
        throw std::logic_error("FormatSpringTable: non-finite value in column " + table.columns[c] + " row " +
                               std::to_string(r + 1));
      if (c) *p++ = ',';
      char* end = nullptr;
      if (significant_digits != kRoundTripDigits && significant_digits <= 12)
        end = FormatSignificantDigits(p, v, significant_digits);
      if (end == nullptr) {
        end = significant_digits == kRoundTripDigits || significant_digits == 17
                  ? std::to_chars(p, p + 24, v).ptr  // 17 digits always round-trip
                  : std::to_chars(p, p + 24, v, std::chars_format::general, significant_digits).ptr;
      }
      p = end;
    }
    *p++ = '\n';
  }
  os.append(chunk.data(), static_cast<std::size_t>(p - chunk.data()));
  return os;
}

void WriteSpringTable(const std::filesystem::path& file, const SpringTable& table, int significant_digits) {
  WriteFileAtomically(file, FormatSpringTable(table, significant_digits));
}

}  // namespace simchair
