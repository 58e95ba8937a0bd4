// What a PX4 ULog file holds besides its topic data: header, flag bits, INFO and INFO_MULTI
// values, parameters and their defaults, logged strings, dropouts, formats and subscriptions.
//
// Clock: `t_log_s` and `*_us` times are the logger's monotonic clock (PX4 boot time), as ULog
// timestamps are. Offsets are 0-based byte offsets of a message's 3-byte header in the file.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/ulog/ulog_format.h"

namespace boresight::ulog {

// The value of an INFO ('I') or INFO_MULTI ('M') message, whose key reads "type name".
struct InfoValue {
  std::string type;                 // as in the key: "char[8]", "int32_t", "uint32_t"
  std::vector<std::uint8_t> bytes;  // the value as stored (little-endian)
  std::string text;                 // char arrays verbatim (trailing NULs removed), numbers in
                                    // decimal, number arrays separated by spaces
  std::optional<double> number;     // a scalar number's value
};

// A subscription ('A'): DATA records with msg_id carry the format `topic`, instance multi_id.
struct Subscription {
  int msg_id = 0;
  int multi_id = 0;          // instance of a topic logged more than once (0 first)
  std::string topic;         // format name
  std::int64_t offset = 0;   // of the 'A' message
  bool usable = false;       // its format is defined and can be laid out
  std::string problem;       // why it is not usable
  int size_bytes = 0;        // record size of the format
  int min_size_bytes = 0;    // size_bytes less a trailing padding field a writer may omit
  std::int64_t records = 0;  // DATA records read
  bool removed = false;      // an unsubscription ('R') ended it
};

// A dropout mark ('O'): the logger lost messages for duration_s.
struct Dropout {
  std::int64_t offset = 0;
  double duration_s = 0.0;
};

// A logged string ('L', or 'C' with a tag).
struct LoggedString {
  std::int64_t offset = 0;
  int level = 0;  // 0 emergency .. 7 debug (Linux kernel levels)
  int tag = -1;   // 'C' messages only; -1 for 'L'
  double t_log_s = 0.0;
  std::string text;
};

// A parameter ('P') that changed during logging (a 'P' message in the data section).
struct ParameterChange {
  std::int64_t offset = 0;
  std::string name;
  double value = 0.0;
  double t_log_s = 0.0;  // timestamp of the last DATA record before it (0 when none)
};

struct Contents {
  int version = 0;                   // header version byte (0, 1; 2 and later read as 1)
  std::uint64_t t_log_start_us = 0;  // header timestamp: when logging started
  std::array<std::uint8_t, 8> compat_flags{};
  std::array<std::uint8_t, 8> incompat_flags{};
  std::vector<std::int64_t> appended_offsets;  // valid appended-data offsets, ascending
  std::map<std::string, InfoValue> info;       // INFO by name (the key without its type)
  std::map<std::string, std::vector<InfoValue>> info_multi;  // INFO_MULTI; continued parts joined
  std::map<std::string, double> initial_parameters;          // 'P' in the definitions section
  std::vector<ParameterChange> parameter_changes;  // 'P' in the data section, in file order
  std::map<std::string, double> system_default_parameters;  // 'Q' with bit 0 of default_types
  std::map<std::string, double> config_default_parameters;  // 'Q' with bit 1 of default_types
  std::vector<LoggedString> logged_strings;
  std::vector<Dropout> dropouts;
  FormatSet formats;
  std::map<int, Subscription> subscriptions;  // by msg_id
};

}  // namespace boresight::ulog
