// The message layer of a PX4 ULog file: header, definitions and data sections, appended data,
// and recovery from corruption. Topic contents are handed to a callback; io/ulog/ulog_reader.h
// turns them into a SensorLog.
//
// Layout (PX4 "ULog File Format"): a 16-byte header ("ULog" 01 12 35, version byte, uint64
// logging start in microseconds), then messages of a 3-byte header (uint16 size of the body,
// uint8 type) and the body. Everything little-endian. Times are the logger's clock.
//
// What is repaired, rejected and reported (in the ReadReport; offsets are byte offsets):
// - a message that cannot be what its header says (impossible size for its type, DATA with an
//   unknown msg_id or a size that does not fit its format, a SYNC with the wrong magic, garbage
//   type byte): the bytes from there up to the next message that checks out (itself and the one
//   after it, or a SYNC) are skipped and counted (bytes_skipped, one bad record, a warning);
// - a message of a type this reader does not know but that is framed correctly (the message
//   after it checks out): ignored and counted under "unknown type 'X'";
// - a body that fails its own checks (bad FORMAT text, parameter of a wrong type): bad record;
// - the file ending inside a message: truncated_tail, truncated_tail_offset;
// - appended data (FLAG_BITS DATA_APPENDED): the section before each appended offset ends there;
//   a message cut by it is discarded and its bytes counted as skipped; each appended section is
//   reported with its offset and size; offsets that cannot be right are ignored and reported;
// - DROPOUT marks: listed in Contents and warned about with their duration.
// Rejected outright (InputError naming the source and offset): a file shorter than the header,
// wrong magic, unknown incompatible flag bits (the specification forbids reading such logs).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "calib/imu/sensor_log.h"
#include "io/ulog/ulog_contents.h"
#include "io/ulog/ulog_warnings.h"

namespace boresight::ulog {

// Called for every DATA record whose subscription is usable and whose size fits its format.
// `record` holds the record's bytes (the format's layout; a trailing padding field may be
// missing); `offset` is the DATA message's offset in the file.
using DataHandler = std::function<void(const Subscription& subscription,
                                       std::span<const std::uint8_t> record, std::int64_t offset)>;

// Parses the whole log in `bytes`, named `source` in messages. Fills *contents and *report
// (source, bytes_read, bytes_skipped, records_read = messages accepted, bad_records,
// truncated_tail, messages_by_name: DATA records by topic ("topic" for multi_id 0, "topic[k]"
// otherwise) and every other message by its type name (FORMAT, INFO, INFO_MULTI, PARAMETER,
// PARAMETER_DEFAULT, FLAG_BITS, ADD_LOGGED_MSG, REMOVE_LOGGED_MSG, LOGGING, LOGGING_TAGGED,
// SYNC, DROPOUT)). Warnings go through *warnings.
void ParseUlog(std::span<const std::uint8_t> bytes, const std::string& source,
               const DataHandler& on_data, Contents* contents, ReadReport* report,
               WarningSink* warnings);

}  // namespace boresight::ulog
