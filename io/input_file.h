// Opening input files with an InputError that names the file when it cannot be read.
#pragma once

#include <filesystem>
#include <fstream>

namespace boresight {

// Opens `path` for reading (binary mode: readers see the bytes as they are, CRLF included).
// Throws InputError (source = the path as given, line 0) when the file does not exist, is a
// directory, or cannot be opened.
std::ifstream OpenInputFile(const std::filesystem::path& path);

}  // namespace boresight
