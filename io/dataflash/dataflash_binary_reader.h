// Reader of ArduPilot DataFlash binary logs (.bin) held in memory.
//
// Decoding is driven by the log's own FMT records only (see dataflash_format.h); the messages
// used, their units and frames are listed in dataflash_binding.h and dataflash_assembler.h.
// One pass over the bytes, no allocation per record (only the output vectors grow).
//
// Framing and repair, all counted in SensorLog::report (ReadReport) with byte offsets:
// - A record is accepted where `A3 95 <type>` starts, the type has a definition, and the next
//   record also starts with `A3 95` (or the record ends exactly at the end of the input).
// - Bytes that cannot start such a record (garbage, zero blocks, types without FMT) are skipped
//   up to the next candidate that passes the same test: bytes_skipped grows, and one warning per
//   skipped run names its offset, length and what it looked like.
// - A record whose successor does not start with `A3 95` is cut when the next valid record starts
//   inside it: it is rejected (bad_records, its bytes count as skipped); otherwise it is kept and
//   what follows it is skipped.
// - A record that runs past the end of the input is the truncated tail: the end of the data,
//   reported with its offset (truncated_tail, truncated_tail_offset).
// Throws InputError (source, line 0) when the input is empty or holds no DataFlash record at all.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_read_options.h"

namespace boresight {

// Decodes `bytes`, a whole binary log. `source` (usually the file name) names it in warnings.
SensorLog ReadDataflashBinary(std::span<const std::uint8_t> bytes, const std::string& source,
                              const DataflashReadOptions& options = {});

}  // namespace boresight
