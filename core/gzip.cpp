#include "core/gzip.h"

#include <zlib.h>

#include <stdexcept>

namespace simchair {

std::string GzipCompress(std::string_view content, int level) {
  z_stream stream{};
  // windowBits 15 + 16: a gzip wrapper (default header: mtime 0, no name).
  if (deflateInit2(&stream, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("gzip: deflateInit2 failed");
  std::string out(deflateBound(&stream, static_cast<uLong>(content.size())) + 32, '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(content.data()));
  stream.avail_in = static_cast<uInt>(content.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  const std::size_t written = stream.total_out;
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("gzip: deflate did not finish (status " + std::to_string(status) + ")");
  out.resize(written);
  return out;
}

}  // namespace simchair
