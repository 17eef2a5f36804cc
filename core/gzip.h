// gzip (RFC 1952) compression of a file's content in memory, and back, through zlib:
// `--timeseries-format csv.gz` writes the CSV text this way (gunzip, zcat,
// pandas and Python's gzip module read it). The header carries no name and
// no time stamp, so the same text always gives the same bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace simchair {

// Throws std::runtime_error only if zlib itself fails (out of memory).
std::string GzipCompress(std::string_view content, int level = 6);

// Whether `content` starts as a gzip stream does (0x1f 0x8b).
bool IsGzip(std::string_view content);

// The content of a gzip stream (`simchair rainflow` reads timeseries.csv.gz
// this way). InputError naming `name` when it is not complete, valid gzip or
// would inflate beyond `max_bytes`.
std::string GzipDecompress(std::string_view gzip, const std::string& name, std::size_t max_bytes);

}  // namespace simchair
