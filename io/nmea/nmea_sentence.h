// NMEA 0183 sentence framing: `$` (or `!` for encapsulated sentences) + address + `,` fields +
// `*` + two hex digits. The checksum is the XOR of every byte between the start character and
// `*`, exclusive of both. Works on one sentence's text; splitting a stream into lines and
// sentences is the reader's job (nmea_reader.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace boresight {

// One framed sentence (it owns copies of its fields).
struct NmeaSentence {
  std::string address;                 // "GPGGA", "PTNTHPR", "AIVDM"
  std::string talker;                  // "GP"; for proprietary sentences "P" + vendor: "PTNT"
  std::string type;                    // "GGA"; for proprietary sentences the address: "PASHR"
  std::vector<std::string> fields;     // fields[0] is field 1 (the first after the address)
  std::uint8_t checksum_given = 0;     // the two hex digits after `*`
  std::uint8_t checksum_computed = 0;  // XOR between the start character and `*`

  // Field i (1-based, as sentence tables number them); empty when the sentence is shorter.
  [[nodiscard]] std::string_view Field(int i) const {
    return i >= 1 && i <= static_cast<int>(fields.size()) ? fields[i - 1] : std::string_view();
  }
  [[nodiscard]] bool checksum_ok() const { return checksum_given == checksum_computed; }
};

// Outcome of framing one sentence.
enum class NmeaFrameStatus {
  kOk,            // framed, checksum matches
  kBadChecksum,   // framed, checksum differs (see checksum_given / checksum_computed)
  kNonPrintable,  // holds a byte outside printable ASCII 0x20..0x7E (binary garbage)
  kNoChecksum,    // no `*HH` at the end: the sentence was cut (or never had one)
  kMalformed,     // no start character, empty or bad address
};

// 8-bit XOR of all bytes of `text` (pass the bytes between the start character and `*`).
std::uint8_t NmeaChecksum(std::string_view text);

// Frames `text`, which must start with `$` or `!` and end with the two checksum digits (trailing
// spaces, CR and LF are ignored). Fills *sentence whenever the status is kOk or kBadChecksum.
NmeaFrameStatus FrameNmeaSentence(std::string_view text, NmeaSentence* sentence);

// "$" + body + "*HH" with the correct checksum (for writers and tests).
std::string WithNmeaChecksum(std::string_view body);

}  // namespace boresight
