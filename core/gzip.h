// gzip (RFC 1952) compression of a file's content in memory, through zlib:
// `--timeseries-format csv.gz` writes the CSV text this way (gunzip, zcat,
// pandas and Python's gzip module read it). The header carries no name and
// no time stamp, so the same text always gives the same bytes.
#pragma once

#include <string>
#include <string_view>

namespace simchair {

// Throws std::runtime_error only if zlib itself fails (out of memory).
std::string GzipCompress(std::string_view content, int level = 6);

}  // namespace simchair
