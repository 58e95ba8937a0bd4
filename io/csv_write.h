// Writing CSV records that CsvTable (csv_table.h) reads back unchanged.
#pragma once

#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace boresight {

// The field as CSV text: unchanged when it is safe, otherwise enclosed in double quotes with inner
// quotes doubled. Quoted are fields that contain ',', '"', a line break, start or end with a space
// or tab, or start with '#' (which would otherwise begin a comment line).
std::string CsvField(std::string_view text);

// Writes the fields (each passed through CsvField) separated by ',' and ended by '\n'. A record of
// a single empty field is written as "" so that it is not read as a blank line.
void WriteCsvRecord(std::ostream& out, std::span<const std::string> fields);

}  // namespace boresight
