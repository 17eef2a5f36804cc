// The file format of a passage's time series (`--timeseries-format` of
// `simchair simulate` and `simchair run`): the stage writes exactly one of
//   csv     timeseries.csv     the simchair table (core/spring_table.h), the default
//   csv.gz  timeseries.csv.gz  the same text, gzip-compressed (zcat gives timeseries.csv byte for byte)
//   mat     timeseries.mat     MAT v7.3, one variable per column with its unit (stages/mat_table_writer.h)
// The tables between stages stay CSV; this is the format for people and their
// tools (MATLAB, Octave, h5py, pandas).
#pragma once

#include <filesystem>
#include <string>

#include "core/spring_table.h"

namespace simchair {

enum class TimeseriesFormat { kCsv, kCsvGz, kMat };

// InputError naming `option` and the value unless it is csv, csv.gz or mat.
TimeseriesFormat ParseTimeseriesFormat(const std::string& text, const std::string& option = "--timeseries-format");
std::string TimeseriesFormatName(TimeseriesFormat format);  // "csv", "csv.gz", "mat"
std::string TimeseriesFileName(TimeseriesFormat format);    // "timeseries.csv", ...

// Writes dir/TimeseriesFileName(format) atomically; csv and csv.gz at
// `significant_digits` (the MAT file holds the full doubles).
std::filesystem::path WriteTimeseriesFile(const std::filesystem::path& dir, const SpringTable& table,
                                          TimeseriesFormat format, int significant_digits);

// Reads a table in any of the three formats, told apart by content (gzip's
// magic bytes, MAT's "MATLAB" header), else CSV: the checks of
// core/spring_table.h (columns, layout, rows) hold for each. InputError
// naming the file.
SpringTable ReadTableFile(const std::filesystem::path& file, const TableReadOptions& options);

}  // namespace simchair
