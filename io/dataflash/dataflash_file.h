// Reading an ArduPilot DataFlash log file, binary (.bin) or text (.log), memory-mapped.
//
// The form is taken from the content, not the name: a file that is printable text from its first
// byte (an optional UTF-8 byte order mark aside) and has a line starting with `FMT` within its
// first 4 KiB is a text log, every other file a binary one. Decoding, units, frames and the report
// are those of dataflash_binary_reader.h and dataflash_text_reader.h; the report's source is the
// path as given.
#pragma once

#include <filesystem>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_read_options.h"

namespace boresight {

// Throws InputError when the file cannot be opened or mapped, is empty, or holds no DataFlash
// record.
SensorLog ReadDataflashFile(const std::filesystem::path& path,
                            const DataflashReadOptions& options = {});

}  // namespace boresight
