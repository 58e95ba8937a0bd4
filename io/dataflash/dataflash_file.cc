#include "io/dataflash/dataflash_file.h"

#include <algorithm>
#include <string_view>

#include "io/dataflash/dataflash_binary_reader.h"
#include "io/dataflash/dataflash_text_reader.h"
#include "io/dataflash/mapped_file.h"

namespace boresight {
namespace {

bool LooksLikeText(std::span<const std::uint8_t> bytes) {
  // Text: printable from the start, with a line starting with "FMT" in the first 4 KiB.
  const std::size_t head = std::min<std::size_t>(bytes.size(), 4096);
  bool line_start = true;
  for (std::size_t i = 0; i < head; ++i) {
    const std::uint8_t c = bytes[i];
    const bool printable = (c >= 0x20 && c < 0x7F) || c == '\t' || c == '\r' || c == '\n' ||
                           (i < 3 && c >= 0x80);  // a UTF-8 byte order mark
    if (!printable) {
      return false;
    }
    if (line_start && head - i >= 3 && c == 'F' && bytes[i + 1] == 'M' && bytes[i + 2] == 'T') {
      return true;
    }
    line_start = c == '\n';
  }
  return false;
}

}  // namespace

SensorLog ReadDataflashFile(const std::filesystem::path& path,
                            const DataflashReadOptions& options) {
  const MappedFile file(path);
  const std::span<const std::uint8_t> bytes = file.bytes();
  if (LooksLikeText(bytes)) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") {
      text.remove_prefix(3);
    }
    return ReadDataflashText(text, file.name(), options);
  }
  return ReadDataflashBinary(bytes, file.name(), options);
}

}  // namespace boresight
