// Reader of ArduPilot DataFlash logs in their text form (.log, as Mission Planner and mavlogdump
// write them): one record per line, `NAME, value, value, ...`.
//
// The lines `FMT, type, length, name, format, columns...` define the messages exactly as the
// binary FMT records do, and the same messages, units and frames result (dataflash_binding.h,
// dataflash_assembler.h). Text values are printed already scaled by their format character
// (latitude in degrees, `c` fields in units, not hundredths), so only the unit conversions of
// dataflash_binding.h apply (MAG milligauss -> gauss, TimeUS -> s, degrees -> radians).
//
// Syntax: fields separated by ',', blanks around them ignored; line ends LF or CRLF; blank lines
// ignored. A last text field (n, N, Z) may itself contain commas (MSG lines).
// Bad input, each counted in the report with its 1-based line number:
// - lines before the first FMT line are skipped (bytes_skipped, one warning);
// - a line whose message has no FMT, or whose number of values differs from its FMT, is a bad
//   record; when it is the last line and lacks its line end it is the truncated tail instead.
// Throws InputError (source, line 0) when the input is empty or has no FMT line.
#pragma once

#include <istream>
#include <string>
#include <string_view>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_read_options.h"

namespace boresight {

// Decodes the whole text log `text`; `source` names it in warnings.
SensorLog ReadDataflashText(std::string_view text, const std::string& source,
                            const DataflashReadOptions& options = {});
// Reads `in` to its end and decodes it as above.
SensorLog ReadDataflashText(std::istream& in, const std::string& source,
                            const DataflashReadOptions& options = {});

}  // namespace boresight
