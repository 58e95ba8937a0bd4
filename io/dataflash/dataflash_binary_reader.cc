#include "io/dataflash/dataflash_binary_reader.h"

#include <cstring>

#include "io/dataflash/dataflash_assembler.h"
#include "io/dataflash/dataflash_format.h"
#include "io/dataflash/dataflash_record.h"
#include "io/input_error.h"

namespace boresight {
namespace {

using dataflash::DataflashAssembler;
using dataflash::kHeadByte1;
using dataflash::kHeadByte2;
using dataflash::RecordLocation;

class BinaryDecoder {
 public:
  BinaryDecoder(std::span<const std::uint8_t> bytes, DataflashAssembler* assembler)
      : p_(bytes.data()),
        n_(static_cast<std::int64_t>(bytes.size())),
        assembler_(*assembler),
        lengths_(assembler->lengths()) {}

  void Run() {
    std::int64_t o = 0;
    while (o < n_) {
      const std::int64_t length = RecordLengthAt(o);
      if (length == 0) {
        if (n_ - o < 3 && p_[o] == kHeadByte1 && (n_ - o == 1 || p_[o + 1] == kHeadByte2)) {
          TruncatedTail(o);
          return;
        }
        // Not a record start: skip to the next candidate.
        const std::int64_t next = FindCandidate(o + 1);
        Skip(o, next, "");
        o = next;
        continue;
      }
      const std::int64_t end = o + length;
      if (end > n_) {
        TruncatedTail(o);
        return;
      }
      if (NextStartsRecord(end)) {
        Decode(o);
        o = end;
        continue;
      }
      // The record is not followed by another one: either it is cut (bytes lost inside it, the
      // next record starts within it) or it is whole and garbage follows it.
      const std::int64_t next = FindCandidate(o + 1);
      if (next < end) {
        ++assembler_.report().bad_records;
        Skip(o, next, "cut " + NameOf(p_[o + 2]) + " record (the next record starts inside it)");
      } else {
        Decode(o);
        Skip(end, next, "");
      }
      o = next;
    }
  }

 private:
  // Length of the record starting at `o`, 0 when no defined record starts there.
  [[nodiscard]] std::int64_t RecordLengthAt(std::int64_t o) const {
    if (n_ - o < 3 || p_[o] != kHeadByte1 || p_[o + 1] != kHeadByte2) {
      return 0;
    }
    return lengths_[p_[o + 2]];
  }

  // True when `end` is the end of the input or the start of another record header (a lone A3 as
  // the last byte counts: it is the start of a truncated tail).
  [[nodiscard]] bool NextStartsRecord(std::int64_t end) const {
    if (end == n_) {
      return true;
    }
    if (p_[end] != kHeadByte1) {
      return false;
    }
    return end + 1 == n_ || p_[end + 1] == kHeadByte2;
  }

  // The first offset >= from where a defined record starts and is followed by another record
  // header (or runs to or past the end of the input); n_ when there is none.
  [[nodiscard]] std::int64_t FindCandidate(std::int64_t from) const {
    std::int64_t i = from;
    while (i < n_) {
      const void* hit = std::memchr(p_ + i, kHeadByte1, static_cast<std::size_t>(n_ - i));
      if (hit == nullptr) {
        return n_;
      }
      i = static_cast<const std::uint8_t*>(hit) - p_;
      if (n_ - i < 3) {
        // A header cut by the end of the input: the truncated tail if it can still be one.
        return (n_ - i == 1 || p_[i + 1] == kHeadByte2) ? i : n_;
      }
      const std::int64_t length = RecordLengthAt(i);
      if (length > 0 && (i + length >= n_ || NextStartsRecord(i + length))) {
        return i;
      }
      ++i;
    }
    return n_;
  }

  void Decode(std::int64_t o) {
    const std::uint8_t type = p_[o + 2];
    const RecordLocation where{o, 0};
    if (type == dataflash::kFmtType) {
      const std::uint8_t* r = p_ + o;
      assembler_.DefineFormat(r[3], r[4], dataflash::FixedText(r + 5, 4),
                              dataflash::FixedText(r + 9, 16), dataflash::FixedText(r + 25, 64),
                              where);
      return;
    }
    assembler_.AddRecord(type, dataflash::RecordFields::FromBinary(p_ + o), where);
  }

  void Skip(std::int64_t from, std::int64_t to, const std::string& what) {
    if (to <= from) {
      return;
    }
    const std::int64_t count = to - from;
    assembler_.report().bytes_skipped += count;
    std::string text = "skipped " + std::to_string(count) + " bytes";
    if (!what.empty()) {
      text += ": " + what;
    } else if (count >= 3 && p_[from] == kHeadByte1 && p_[from + 1] == kHeadByte2 &&
               lengths_[p_[from + 2]] == 0) {
      text += ": message type " + std::to_string(p_[from + 2]) + " has no FMT definition";
    } else {
      bool zeros = true;
      for (std::int64_t i = from; i < to && zeros; ++i) {
        zeros = p_[i] == 0;
      }
      text += zeros ? ": all zero" : ": no record header";
    }
    text += to == n_ ? ", up to the end of the data"
                     : ", resynchronised at offset " + std::to_string(to);
    assembler_.Warn(RecordLocation{from, 0}, text);
  }

  void TruncatedTail(std::int64_t o) {
    ReadReport& report = assembler_.report();
    report.truncated_tail = true;
    report.truncated_tail_offset = o;
    report.bytes_skipped += n_ - o;
    const std::string what = n_ - o < 3 ? "a record header"
                                        : NameOf(p_[o + 2]) + " record of " +
                                              std::to_string(lengths_[p_[o + 2]]) + " bytes";
    assembler_.Warn(RecordLocation{o, 0}, "truncated tail: the input ends " +
                                              std::to_string(n_ - o) + " bytes into " + what +
                                              "; end of data");
  }

  [[nodiscard]] std::string NameOf(std::uint8_t type) const {
    const dataflash::MessageFormat* format = assembler_.format(type);
    return format != nullptr ? format->name : "type " + std::to_string(type);
  }

  const std::uint8_t* p_;
  std::int64_t n_;
  DataflashAssembler& assembler_;
  const std::array<int, 256>& lengths_;
};

}  // namespace

SensorLog ReadDataflashBinary(std::span<const std::uint8_t> bytes, const std::string& source,
                              const DataflashReadOptions& options) {
  if (bytes.empty()) {
    throw InputError(source, 0, "", "file is empty, a DataFlash log was expected");
  }
  DataflashAssembler assembler(source, options);
  assembler.report().bytes_read = static_cast<std::int64_t>(bytes.size());
  assembler.set_binary_input_bytes(static_cast<std::int64_t>(bytes.size()));
  BinaryDecoder(bytes, &assembler).Run();
  SensorLog log = assembler.Finish();
  if (log.report.records_read == 0) {
    throw InputError(source, 0, "",
                     "no DataFlash record found in " + std::to_string(bytes.size()) +
                         " bytes (not a DataFlash .bin log?)");
  }
  return log;
}

}  // namespace boresight
