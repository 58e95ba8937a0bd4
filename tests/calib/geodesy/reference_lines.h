// Reads the reference values of tests/data/geodesy (lines "<kind> <field> <field> ...", '#'
// starts a comment line) for the geodesy tests.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace boresight::testing {

// Agreement required with the reference values.
constexpr double kToleranceM = 1e-6;
constexpr double kToleranceDeg = 1e-9;

// WGS84 as published: a = 6378137 m, f = 1 / 298.257223563, b = a (1 - f).
constexpr double kWgs84AM = 6378137.0;
constexpr double kWgs84BM = kWgs84AM * (1.0 - 1.0 / 298.257223563);

struct ReferenceLine {
  int line_number = 0;              // 1-based line in the file, for failure messages
  std::vector<std::string> fields;  // the fields after the kind
  double Number(size_t index) const { return std::stod(fields.at(index)); }
};

// All lines of `kind` in tests/data/geodesy/<file_name>, each with `field_count` fields after
// the kind. Throws std::runtime_error if the file is missing or a line is malformed.
inline std::vector<ReferenceLine> ReadReferenceLines(const std::string& file_name,
                                                     const std::string& kind, size_t field_count) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/geodesy/" + file_name;
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::vector<ReferenceLine> lines;
  std::string text;
  int line_number = 0;
  while (std::getline(file, text)) {
    ++line_number;
    if (text.empty() || text[0] == '#') continue;
    std::istringstream tokens(text);
    std::string line_kind;
    tokens >> line_kind;
    if (line_kind != kind) continue;
    ReferenceLine line;
    line.line_number = line_number;
    for (std::string field; tokens >> field;) line.fields.push_back(field);
    if (line.fields.size() != field_count) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected " +
                               std::to_string(field_count) + " fields after " + kind);
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace boresight::testing
