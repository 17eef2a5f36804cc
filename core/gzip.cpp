#include "core/gzip.h"

#include <zlib.h>

#include <stdexcept>
#include <string>

#include "core/error.h"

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

bool IsGzip(std::string_view content) {
  return content.size() >= 2 && static_cast<unsigned char>(content[0]) == 0x1f &&
         static_cast<unsigned char>(content[1]) == 0x8b;
}

std::string GzipDecompress(std::string_view gzip, const std::string& name, std::size_t max_bytes) {
  z_stream stream{};
  if (inflateInit2(&stream, 15 + 16) != Z_OK) throw std::runtime_error("gzip: inflateInit2 failed");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gzip.data()));
  stream.avail_in = static_cast<uInt>(gzip.size());
  std::string out;
  char buffer[1 << 16];
  int status = Z_OK;
  while (status == Z_OK) {
    stream.next_out = reinterpret_cast<Bytef*>(buffer);
    stream.avail_out = sizeof(buffer);
    status = inflate(&stream, Z_NO_FLUSH);
    out.append(buffer, sizeof(buffer) - stream.avail_out);
    if (out.size() > max_bytes) {
      inflateEnd(&stream);
      throw InputError(name + ": inflates to more than " + std::to_string(max_bytes) + " bytes");
    }
    if (status == Z_BUF_ERROR && stream.avail_in == 0) break;  // input ended before the stream did
  }
  const std::string reason = stream.msg ? stream.msg : "cut short";
  inflateEnd(&stream);
  if (status != Z_STREAM_END)
    throw InputError(name + ": not a complete gzip stream (" + reason +
                     "); expected a file written by `--timeseries-format csv.gz`");
  return out;
}

}  // namespace simchair
