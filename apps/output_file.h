// Writing an output file so that a failed or interrupted run never leaves a half-written one:
// the content goes to NAME.partial beside the target, is checked, and is then renamed over NAME.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace boresight::apps {

// Calls write(std::ostream&) on a temporary file and renames it to `path`. Throws
// std::runtime_error naming the file when it cannot be opened or written.
template <typename Write>
void WriteFileAtomically(const std::filesystem::path& path, Write write) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    write(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace boresight::apps
