#include "stages/timeseries_file.h"

#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gzip.h"
#include "core/user_files.h"
#include "stages/mat_table_writer.h"

namespace simchair {

TimeseriesFormat ParseTimeseriesFormat(const std::string& text, const std::string& option) {
  if (text == "csv") return TimeseriesFormat::kCsv;
  if (text == "csv.gz") return TimeseriesFormat::kCsvGz;
  if (text == "mat") return TimeseriesFormat::kMat;
  throw InputError(option + ": got '" + text + "', expected csv, csv.gz or mat");
}

std::string TimeseriesFormatName(TimeseriesFormat format) {
  switch (format) {
    case TimeseriesFormat::kCsv: return "csv";
    case TimeseriesFormat::kCsvGz: return "csv.gz";
    case TimeseriesFormat::kMat: return "mat";
  }
  return "?";
}

std::string TimeseriesFileName(TimeseriesFormat format) { return "timeseries." + TimeseriesFormatName(format); }

std::filesystem::path WriteTimeseriesFile(const std::filesystem::path& dir, const SpringTable& table,
                                          TimeseriesFormat format, int significant_digits) {
  const std::filesystem::path file = dir / TimeseriesFileName(format);
  switch (format) {
    case TimeseriesFormat::kCsv: WriteSpringTable(file, table, significant_digits); break;
    case TimeseriesFormat::kCsvGz:
      WriteFileAtomically(file, GzipCompress(FormatSpringTable(table, significant_digits)));
      break;
    case TimeseriesFormat::kMat: {
      // The MAT file holds the full doubles: no significant_digits entry
      // (it said 6 of the CSV's rounding although nothing was rounded).
      SpringTable full = table;
      std::erase_if(full.metadata.entries, [](const auto& entry) { return entry.first == "significant_digits"; });
      WriteMatTable(file, full);
      break;
    }
  }
  return file;
}

SpringTable ReadTableFile(const std::filesystem::path& file, const TableReadOptions& options) {
  const std::string what = "a simchair table (CSV, CSV.gz or MAT)";
  const std::string content = ReadUserFile(file, what, kMaxTableFileBytes);
  if (IsGzip(content))
    return ParseSpringTable(GzipDecompress(content, file.string(), kMaxTableFileBytes), file.string(), options);
  if (content.rfind("MATLAB", 0) == 0) {
    // Through the CSV form, so that every check of the CSV reader applies.
    const SpringTable table = ReadMatTable(file);
    return ParseSpringTable(FormatSpringTable(table), file.string(), options);
  }
  return ParseSpringTable(content, file.string(), options);
}

}  // namespace simchair
