#include "core/user_files.h"

#include <unistd.h>

#include <fstream>
#include <iterator>
#include <system_error>

#include "core/error.h"

namespace simchair {

namespace fs = std::filesystem;

namespace {

std::string KindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::regular: return "a file";
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a pipe";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

std::string ReadUserFile(const fs::path& file, const std::string& what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found)
    throw InputError(file.string() + ": no such file; expected " + what);
  if (ec) throw InputError(file.string() + ": cannot read (" + ec.message() + "); expected " + what);
  if (status.type() != fs::file_type::regular)
    throw InputError(file.string() + ": " + KindOf(status.type()) + ", expected " + what + " (a regular file)");
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read (" + ec.message() + "); expected " + what);
  if (bytes > max_bytes)
    throw InputError(file.string() + ": " + std::to_string(bytes) + " bytes, expected " + what + " of at most " +
                     std::to_string(max_bytes) + " bytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open (permission denied?); expected " + what);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(file.string() + ": read error; expected " + what);
  return text;
}

void PrepareOutputDirectory(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw InputError(option + " " + dir.string() + ": " + KindOf(status.type()) + ", expected a directory (or a path to create)");
  if (!fs::exists(status)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(option + " " + dir.string() + ": cannot create the directory (" + ec.message() + ")");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(option + " " + dir.string() + ": the directory is not writable (permission denied)");
}

}  // namespace simchair
