#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <system_error>

#include "core/error.h"

namespace simchair {

void WriteFileAtomically(const std::filesystem::path& file, std::string_view content) {
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw InputError(file.parent_path().string() + ": cannot create directory: " + ec.message());
  }
  // PID and a number of this process's own: two threads writing files of
  // the same name never share a temporary.
  static std::atomic<long> next_temporary{0};
  const std::filesystem::path temporary = file.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) +
                                          "." + std::to_string(next_temporary++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(temporary.string() + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      throw InputError(temporary.string() + ": write failed (disk full?)");
    }
  }
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(file.string() + ": cannot rename temporary file into place");
  }
}

}  // namespace simchair
