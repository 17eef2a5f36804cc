// A simchair table (core/spring_table.h) as a MATLAB MAT file, version 7.3
// (HDF5 inside; MATLAB, Octave, h5py and scipy's HDF5 readers load it), through
// Debian's libmatio: `--timeseries-format mat` writes timeseries.mat this way.
//
// One double column vector (rows x 1) per table column, named as the column
// ("phi_rad", "MC_y_Nm": the unit is in the name); a struct `units` with one
// char field per variable ("rad", "N*m"; core/column_unit.h); a struct
// `metadata` with the table's producer, version, input_hash and further
// "# key: value" entries as char fields. Values are the full doubles (the
// CSV rounds a time series to 6 significant digits, metadata
// significant_digits; the MAT file's metadata has no such entry). A column name that is
// not a MATLAB identifier is made one ('-' -> '_', a leading digit gets "v_")
// and the original is kept in metadata.column_<variable>.
//
// Internal to stages: the time-series file formats (timeseries_file.h) use it.
#pragma once

#include <filesystem>

#include "core/spring_table.h"

namespace simchair {

// Atomic: written to a temporary name in the same directory and renamed when
// complete. InputError naming the file when it cannot be written.
void WriteMatTable(const std::filesystem::path& file, const SpringTable& table);

// The table a MAT file of WriteMatTable holds: every double column vector,
// named as the column was (metadata.column_<variable>), with the metadata's
// input_hash; structs and other variables are skipped. InputError naming the
// file when matio cannot read it or the columns differ in length.
SpringTable ReadMatTable(const std::filesystem::path& file);

// The MATLAB variable name of a column (identity for simchair's own names).
std::string MatVariableName(const std::string& column_name);

}  // namespace simchair
