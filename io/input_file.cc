#include "io/input_file.h"

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "io/input_error.h"

namespace boresight {

std::ifstream OpenInputFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw InputError(name, 0, "", "cannot open: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(name, 0, "", "cannot open: is a directory, expected a file");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::string reason = "cannot open for reading";
    if (errno != 0) {
      reason += " (";
      reason += std::strerror(errno);
      reason += ")";
    }
    throw InputError(name, 0, "", reason);
  }
  return in;
}

}  // namespace boresight
