// MappedFile: a whole file mapped read-only into memory (POSIX mmap), for readers that decode
// large logs in one pass straight from the page cache.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace boresight {

class MappedFile {
 public:
  // Maps `path`. Throws InputError (source = the path, line 0) when it does not exist, is a
  // directory or cannot be opened or mapped. An empty file gives an empty span.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return {data_, size_}; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace boresight
