#include "io/dataflash/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "io/input_error.h"

namespace boresight {

MappedFile::MappedFile(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw InputError(name_, 0, "", "cannot open: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(name_, 0, "", "cannot open: is a directory, expected a file");
  }
  const int fd = ::open(name_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw InputError(name_, 0, "",
                     std::string("cannot open for reading (") + std::strerror(errno) + ")");
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const int code = errno;
    ::close(fd);
    throw InputError(name_, 0, "", std::string("cannot stat (") + std::strerror(code) + ")");
  }
  size_ = static_cast<std::size_t>(info.st_size);
  if (size_ > 0) {
    void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped == MAP_FAILED) {
      const int code = errno;
      ::close(fd);
      throw InputError(name_, 0, "",
                       std::string("cannot map into memory (") + std::strerror(code) + ")");
    }
    ::madvise(mapped, size_, MADV_SEQUENTIAL);
    data_ = static_cast<const std::uint8_t*>(mapped);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) {
    ::munmap(const_cast<std::uint8_t*>(data_), size_);
  }
}

}  // namespace boresight
