#include "io/nmea/nmea_sentence.h"

#include <cstdio>
#include <utility>

namespace boresight {
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool IsPrintable(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return byte >= 0x20 && byte <= 0x7E;
}

bool IsAddressChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

}  // namespace

std::uint8_t NmeaChecksum(std::string_view text) {
  std::uint8_t sum = 0;
  for (char c : text) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

NmeaFrameStatus FrameNmeaSentence(std::string_view text, NmeaSentence* sentence) {
  while (!text.empty() && (text.back() == '\r' || text.back() == '\n' || text.back() == ' ' ||
                           text.back() == '\t')) {
    text.remove_suffix(1);
  }
  if (text.empty() || (text.front() != '$' && text.front() != '!')) {
    return NmeaFrameStatus::kMalformed;
  }
  for (char c : text) {
    if (!IsPrintable(c)) return NmeaFrameStatus::kNonPrintable;
  }
  if (text.size() < 4 || text[text.size() - 3] != '*' || HexValue(text[text.size() - 2]) < 0 ||
      HexValue(text[text.size() - 1]) < 0) {
    return NmeaFrameStatus::kNoChecksum;
  }
  const std::string_view body = text.substr(1, text.size() - 4);
  const std::size_t comma = body.find(',');
  const std::string_view address = body.substr(0, comma);
  if (address.size() < 2) return NmeaFrameStatus::kMalformed;
  for (char c : address) {
    if (!IsAddressChar(c)) return NmeaFrameStatus::kMalformed;
  }
  NmeaSentence framed;
  framed.address = std::string(address);
  if (address.front() == 'P') {
    framed.talker = std::string(address.substr(0, 4));
    framed.type = std::string(address);
  } else {
    if (address.size() < 3) return NmeaFrameStatus::kMalformed;
    framed.talker = std::string(address.substr(0, 2));
    framed.type = std::string(address.substr(2));
  }
  if (comma != std::string_view::npos) {
    std::string_view rest = body.substr(comma + 1);
    while (true) {
      const std::size_t next = rest.find(',');
      framed.fields.emplace_back(rest.substr(0, next));
      if (next == std::string_view::npos) break;
      rest.remove_prefix(next + 1);
    }
  }
  framed.checksum_given = static_cast<std::uint8_t>(HexValue(text[text.size() - 2]) * 16 +
                                                    HexValue(text[text.size() - 1]));
  framed.checksum_computed = NmeaChecksum(body);
  *sentence = std::move(framed);
  return sentence->checksum_ok() ? NmeaFrameStatus::kOk : NmeaFrameStatus::kBadChecksum;
}

std::string WithNmeaChecksum(std::string_view body) {
  char hex[3];
  std::snprintf(hex, sizeof(hex), "%02X", NmeaChecksum(body));
  std::string text = "$";
  text += body;
  text += '*';
  text += hex;
  return text;
}

}  // namespace boresight
