#include "io/ulog/ulog_parser.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include "io/input_error.h"
#include "io/ulog/ulog_bytes.h"

namespace boresight::ulog {
namespace {

constexpr std::array<std::uint8_t, 7> kMagic = {0x55, 0x4C, 0x6F, 0x67, 0x01, 0x12, 0x35};
constexpr std::array<std::uint8_t, 8> kSyncMagic = {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};
constexpr std::int64_t kHeaderSizeBytes = 16;
constexpr std::int64_t kMessageHeaderBytes = 3;
constexpr int kFlagBitsSizeBytes = 40;
constexpr int kHighestKnownVersion = 2;

std::string OffsetText(std::int64_t offset) { return "offset " + std::to_string(offset); }

std::string TypeText(std::uint8_t type) {
  if (type >= 0x20 && type < 0x7F) return std::string("'") + static_cast<char>(type) + "'";
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02X", type);
  return text;
}

const char* TypeName(std::uint8_t type) {
  switch (type) {
    case 'B':
      return "FLAG_BITS";
    case 'F':
      return "FORMAT";
    case 'I':
      return "INFO";
    case 'M':
      return "INFO_MULTI";
    case 'P':
      return "PARAMETER";
    case 'Q':
      return "PARAMETER_DEFAULT";
    case 'A':
      return "ADD_LOGGED_MSG";
    case 'R':
      return "REMOVE_LOGGED_MSG";
    case 'D':
      return "DATA";
    case 'L':
      return "LOGGING";
    case 'C':
      return "LOGGING_TAGGED";
    case 'S':
      return "SYNC";
    case 'O':
      return "DROPOUT";
    default:
      return nullptr;
  }
}

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '/';
}

std::string_view AsText(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// "type name" of an INFO/PARAMETER key; false when it is not of that shape.
bool SplitKey(std::string_view key, std::string* type, std::string* name) {
  const std::size_t space = key.find(' ');
  if (space == std::string_view::npos || space == 0 || space + 1 >= key.size()) return false;
  const std::string_view name_part = key.substr(space + 1);
  if (!std::all_of(name_part.begin(), name_part.end(), IsKeyChar)) return false;
  *type = std::string(key.substr(0, space));
  *name = std::string(name_part);
  return true;
}

// The basic type and element count of an INFO type ("char[8]", "int32_t").
bool ParseValueType(const std::string& type, BasicType* basic, int* count, bool* is_array) {
  std::string base = type;
  *count = 1;
  *is_array = false;
  const std::size_t bracket = type.find('[');
  if (bracket != std::string::npos) {
    if (type.back() != ']') return false;
    const std::string digits = type.substr(bracket + 1, type.size() - bracket - 2);
    if (digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return false;
    }
    if (digits.size() > 6) return false;
    *count = std::stoi(digits);
    *is_array = true;
    base = type.substr(0, bracket);
  }
  const std::optional<BasicType> parsed = BasicTypeFromName(base);
  if (!parsed) return false;
  *basic = *parsed;
  return true;
}

class Parser {
 public:
  Parser(std::span<const std::uint8_t> bytes, const std::string& source, const DataHandler& on_data,
         Contents* contents, ReadReport* report, WarningSink* warnings)
      : bytes_(bytes),
        size_(static_cast<std::int64_t>(bytes.size())),
        source_(source),
        on_data_(on_data),
        contents_(contents),
        report_(report),
        warnings_(warnings) {}

  void Run() {
    report_->source = source_;
    report_->bytes_read = size_;
    ReadHeader();
    std::int64_t pos = kHeaderSizeBytes;
    if (pos + kMessageHeaderBytes <= size_ && bytes_[pos + 2] == 'B') pos = ReadFlagBits(pos);
    while (pos < size_) pos = Step(pos);
    ReportAppendedSections();
  }

 private:
  std::uint16_t BodySize(std::int64_t pos) const {
    return LoadLittleEndian<std::uint16_t>(bytes_.data() + pos);
  }
  std::uint8_t Type(std::int64_t pos) const { return bytes_[pos + 2]; }
  std::span<const std::uint8_t> Body(std::int64_t pos) const {
    return bytes_.subspan(pos + kMessageHeaderBytes, BodySize(pos));
  }
  std::string Where(std::int64_t offset) const {
    return source_ + ": " + OffsetText(offset) + ": ";
  }
  void Count(const std::string& name) {
    ++report_->messages_by_name[name];
    ++report_->records_read;
  }
  void Bad(const std::string& kind, std::int64_t offset, const std::string& reason) {
    ++report_->bad_records;
    warnings_->Add(kind, Where(offset) + reason);
  }

  void ReadHeader() {
    if (size_ < kHeaderSizeBytes) {
      throw InputError(
          source_, 0, "",
          "file of " + std::to_string(size_) + " bytes is shorter than the 16-byte ULog header");
    }
    if (!std::equal(kMagic.begin(), kMagic.end(), bytes_.begin())) {
      throw InputError(source_, 0, OffsetText(0), "not a ULog file (wrong magic bytes)");
    }
    contents_->version = bytes_[7];
    contents_->t_log_start_us = LoadLittleEndian<std::uint64_t>(bytes_.data() + 8);
    if (contents_->version > kHighestKnownVersion) {
      warnings_->Add("version", Where(7) + "ULog version " + std::to_string(contents_->version) +
                                    " is newer than this reader knows (2): read as version 2");
    }
  }

  // The FLAG_BITS message right after the header; returns the offset after it.
  std::int64_t ReadFlagBits(std::int64_t pos) {
    const std::int64_t end = pos + kMessageHeaderBytes + BodySize(pos);
    if (BodySize(pos) < kFlagBitsSizeBytes || end > size_) {
      Bad("flag bits", pos,
          "FLAG_BITS of " + std::to_string(BodySize(pos)) +
              " bytes (at least 40, within the file): ignored, read as a log without flag bits");
      return std::min(end, size_);
    }
    const std::span<const std::uint8_t> body = Body(pos);
    std::copy_n(body.begin(), 8, contents_->compat_flags.begin());
    std::copy_n(body.begin() + 8, 8, contents_->incompat_flags.begin());
    const auto& incompat = contents_->incompat_flags;
    const bool unknown_bits =
        (incompat[0] & ~0x01) != 0 ||
        std::any_of(incompat.begin() + 1, incompat.end(), [](std::uint8_t b) { return b != 0; });
    if (unknown_bits) {
      std::string hex;
      for (std::uint8_t b : incompat) {
        char text[4];
        std::snprintf(text, sizeof(text), "%02x", b);
        hex += text;
      }
      throw InputError(source_, 0, OffsetText(pos),
                       "unknown incompatible flag bits set (incompat_flags " + hex +
                           "): the log uses a ULog feature this reader does not know");
    }
    const bool data_appended = (incompat[0] & 0x01) != 0;
    std::int64_t previous = end;
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t offset = LoadLittleEndian<std::uint64_t>(body.data() + 16 + 8 * i);
      if (offset == 0) continue;
      const std::string text = "appended offset " + std::to_string(offset);
      if (!data_appended) {
        warnings_->Add("appended",
                       Where(pos) + text + " given without the DATA_APPENDED bit: ignored");
      } else if (offset < static_cast<std::uint64_t>(previous) ||
                 offset > static_cast<std::uint64_t>(size_)) {
        warnings_->Add("appended", Where(pos) + text +
                                       " is not after the definitions and the previous offset "
                                       "or lies beyond the end of the file: ignored");
      } else {
        contents_->appended_offsets.push_back(static_cast<std::int64_t>(offset));
        previous = static_cast<std::int64_t>(offset);
      }
    }
    if (data_appended && contents_->appended_offsets.empty()) {
      warnings_->Add("appended",
                     Where(pos) + "DATA_APPENDED is set but no usable appended offset is given");
    }
    Count("FLAG_BITS");
    return end;
  }

  void ReportAppendedSections() {
    const auto& offsets = contents_->appended_offsets;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const std::int64_t end = i + 1 < offsets.size() ? offsets[i + 1] : size_;
      warnings_->Add("appended", Where(offsets[i]) + "appended data section " +
                                     std::to_string(i + 1) + " of " +
                                     std::to_string(offsets.size()) + ", " +
                                     std::to_string(end - offsets[i]) + " bytes");
    }
  }

  // End of the section `pos` lies in: the next appended offset after it, else the file's end.
  std::int64_t SectionEnd(std::int64_t pos) const {
    for (std::int64_t offset : contents_->appended_offsets) {
      if (offset > pos) return offset;
    }
    return size_;
  }

  // Empty when the message at pos is framed and sized as its type requires and fits before
  // `end`; else why not. Unknown types pass only when the message after them checks out
  // (`look_ahead`).
  std::string Problem(std::int64_t pos, std::int64_t end, bool look_ahead) const {
    if (pos + kMessageHeaderBytes > end) return "message header cut off";
    const int size = BodySize(pos);
    const std::uint8_t type = Type(pos);
    const std::int64_t next = pos + kMessageHeaderBytes + size;
    const bool letter = (type >= 'A' && type <= 'Z') || (type >= 'a' && type <= 'z');
    if (!letter) return "garbage message type " + TypeText(type);
    if (size == 0) return TypeText(type) + " message of size 0";
    if (next > end) return "message of " + std::to_string(size) + " bytes runs past the end";
    const std::span<const std::uint8_t> body = bytes_.subspan(pos + kMessageHeaderBytes, size);
    const auto sized = [&] {
      return TypeText(type) + " message of impossible size " + std::to_string(size);
    };
    switch (type) {
      case 'F':
        return size >= 3 && AsText(body).find(':') != std::string_view::npos
                   ? ""
                   : "FORMAT message without 'name:'";
      case 'I':
      case 'P':
        return size >= 2 && body[0] > 0 && 1 + body[0] <= size ? "" : sized();
      case 'M':
      case 'Q':
        return size >= 3 && body[1] > 0 && 2 + body[1] <= size ? "" : sized();
      case 'A':
        return size >= 4 ? "" : sized();
      case 'R':
      case 'O':
        return size == 2 ? "" : sized();
      case 'L':
        return size >= 9 ? "" : sized();
      case 'C':
        return size >= 11 ? "" : sized();
      case 'S':
        if (size != 8) return sized();
        return std::equal(kSyncMagic.begin(), kSyncMagic.end(), body.begin())
                   ? ""
                   : "SYNC message with wrong magic";
      case 'D': {
        if (size < 2) return sized();
        const int msg_id = LoadLittleEndian<std::uint16_t>(body.data());
        const auto it = contents_->subscriptions.find(msg_id);
        if (it == contents_->subscriptions.end() || it->second.removed) {
          return "DATA with unknown msg_id " + std::to_string(msg_id);
        }
        const Subscription& sub = it->second;
        if (sub.usable && (size - 2 < sub.min_size_bytes || size - 2 > sub.size_bytes)) {
          return "DATA of " + sub.topic + " with " + std::to_string(size - 2) +
                 " bytes, its format has " + std::to_string(sub.size_bytes);
        }
        return "";
      }
      case 'B':
        return "FLAG_BITS after the first message";
      default:
        break;
    }
    if (!look_ahead) return "unknown message type " + TypeText(type);
    if (next == end || Problem(next, end, false).empty()) return "";
    return "unknown message type " + TypeText(type) + " not followed by a valid message";
  }

  // True when a message that checks out starts at pos, followed by another one (or the end).
  bool LooksLikeMessage(std::int64_t pos, std::int64_t end) const {
    if (!Problem(pos, end, false).empty()) return false;
    if (Type(pos) == 'S') return true;
    const std::int64_t next = pos + kMessageHeaderBytes + BodySize(pos);
    return next == end || Problem(next, end, false).empty();
  }

  // Skips from a bad message at pos to the next one that checks out; returns its offset.
  std::int64_t Resync(std::int64_t pos, std::int64_t end, const std::string& reason) {
    std::int64_t next = pos + 1;
    while (next + kMessageHeaderBytes <= end && !LooksLikeMessage(next, end)) ++next;
    if (next + kMessageHeaderBytes > end) next = end;
    report_->bytes_skipped += next - pos;
    ++report_->bad_records;
    warnings_->Add("resync", Where(pos) + reason + ": skipped " + std::to_string(next - pos) +
                                 " bytes to " +
                                 (next == size_ ? std::string("the end of the file")
                                                : "the next valid message at " + OffsetText(next)));
    return next;
  }

  // Reads the message at pos; returns the offset of the next one.
  std::int64_t Step(std::int64_t pos) {
    const std::int64_t end = SectionEnd(pos);
    const bool fits =
        pos + kMessageHeaderBytes <= end && pos + kMessageHeaderBytes + BodySize(pos) <= end;
    if (!fits) {
      if (end < size_) {
        report_->bytes_skipped += end - pos;
        warnings_->Add("appended", Where(pos) + "message cut off by the data appended at " +
                                       OffsetText(end) + ": " + std::to_string(end - pos) +
                                       " bytes discarded");
        return end;
      }
      const bool header_known = pos + kMessageHeaderBytes > size_ || TypeName(Type(pos)) != nullptr;
      if (header_known) {
        report_->truncated_tail = true;
        report_->truncated_tail_offset = pos;
        warnings_->Add("truncated", Where(pos) + "the file ends inside a message (" +
                                        std::to_string(size_ - pos) + " bytes left): end of data");
        return size_;
      }
    }
    const std::string problem = Problem(pos, end, true);
    if (!problem.empty()) return Resync(pos, end, problem);
    Handle(pos);
    return pos + kMessageHeaderBytes + BodySize(pos);
  }

  void Handle(std::int64_t pos) {
    const std::uint8_t type = Type(pos);
    const std::span<const std::uint8_t> body = Body(pos);
    switch (type) {
      case 'F':
        return HandleFormat(pos, body);
      case 'I':
        return HandleInfo(pos, body);
      case 'M':
        return HandleInfoMulti(pos, body);
      case 'P':
        return HandleParameter(pos, body);
      case 'Q':
        return HandleDefaultParameter(pos, body);
      case 'A':
        return HandleSubscription(pos, body);
      case 'R':
        return HandleUnsubscription(pos, body);
      case 'D':
        return HandleData(pos, body);
      case 'L':
      case 'C':
        return HandleLogging(pos, type, body);
      case 'S':
        in_definitions_ = false;
        return Count("SYNC");
      case 'O':
        return HandleDropout(pos, body);
      default:
        break;
    }
    Count("unknown type " + TypeText(type));
    warnings_->Add("unknown type", Where(pos) + "message of unknown type " + TypeText(type) + " (" +
                                       std::to_string(body.size()) + " bytes) ignored");
  }

  void HandleFormat(std::int64_t pos, std::span<const std::uint8_t> body) {
    try {
      Format format = ParseFormat(AsText(body));
      const std::string name = format.name;
      if (!contents_->formats.Add(std::move(format))) {
        warnings_->Add("format", Where(pos) + "format '" + name +
                                     "' defined again: the first definition is kept");
      }
      Count("FORMAT");
    } catch (const FormatError& error) {
      Bad("format", pos, std::string("bad FORMAT: ") + error.what());
    }
  }

  // Reads key and value of an INFO-like body from `start` (the key_len byte).
  bool ReadKeyValue(std::int64_t pos, std::span<const std::uint8_t> body, std::size_t start,
                    const char* what, std::string* name, InfoValue* value) {
    const std::size_t key_len = body[start];
    const std::string_view key = AsText(body.subspan(start + 1, key_len));
    if (!SplitKey(key, &value->type, name)) {
      Bad("info", pos, std::string(what) + " with bad key '" + std::string(key) + "'");
      return false;
    }
    value->bytes.assign(body.begin() + static_cast<std::ptrdiff_t>(start + 1 + key_len),
                        body.end());
    BasicType basic = BasicType::kUint8;
    int count = 1;
    bool is_array = false;
    if (!ParseValueType(value->type, &basic, &count, &is_array)) {
      Bad("info", pos,
          std::string(what) + " '" + *name + "' of unknown type '" + value->type + "'");
      return false;
    }
    const std::size_t expected = static_cast<std::size_t>(count) * BasicTypeSizeBytes(basic);
    if (basic == BasicType::kChar) {
      if (value->bytes.size() != expected) {
        warnings_->Add("info", Where(pos) + what + " '" + *name + "' declared " + value->type +
                                   " holds " + std::to_string(value->bytes.size()) +
                                   " bytes: all of them kept");
      }
      std::string text(value->bytes.begin(), value->bytes.end());
      while (!text.empty() && text.back() == '\0') text.pop_back();
      value->text = std::move(text);
      return true;
    }
    if (value->bytes.size() != expected) {
      Bad("info", pos,
          std::string(what) + " '" + *name + "' of type " + value->type + " holds " +
              std::to_string(value->bytes.size()) + " bytes, expected " + std::to_string(expected) +
              ": rejected");
      return false;
    }
    FieldLocation location;
    location.type = basic;
    location.array_length = count;
    for (int i = 0; i < count; ++i) {
      const double number = *ReadNumber(value->bytes, location, i);
      if (i > 0) value->text += ' ';
      if (IsIntegerType(basic) || basic == BasicType::kBool) {
        const std::uint8_t* element = value->bytes.data() + static_cast<std::size_t>(i) * 8;
        value->text +=
            basic == BasicType::kUint64  ? std::to_string(LoadLittleEndian<std::uint64_t>(element))
            : basic == BasicType::kInt64 ? std::to_string(LoadLittleEndian<std::int64_t>(element))
                                         : std::to_string(static_cast<std::int64_t>(number));
      } else {
        char text[32];
        std::snprintf(text, sizeof(text), "%.17g", number);
        value->text += text;
      }
      if (!is_array) value->number = number;
    }
    return true;
  }

  void HandleInfo(std::int64_t pos, std::span<const std::uint8_t> body) {
    std::string name;
    InfoValue value;
    if (!ReadKeyValue(pos, body, 0, "INFO", &name, &value)) return;
    if (contents_->info.count(name) != 0) {
      warnings_->Add("info",
                     Where(pos) + "INFO '" + name + "' given again: the last value is kept");
    }
    contents_->info[name] = std::move(value);
    Count("INFO");
  }

  void HandleInfoMulti(std::int64_t pos, std::span<const std::uint8_t> body) {
    std::string name;
    InfoValue value;
    const bool is_continued = body[0] != 0;
    if (!ReadKeyValue(pos, body, 1, "INFO_MULTI", &name, &value)) return;
    std::vector<InfoValue>& values = contents_->info_multi[name];
    if (is_continued && !values.empty()) {
      InfoValue& last = values.back();
      last.bytes.insert(last.bytes.end(), value.bytes.begin(), value.bytes.end());
      last.text += value.text;
      last.number.reset();
    } else {
      if (is_continued) {
        warnings_->Add("info", Where(pos) + "INFO_MULTI '" + name +
                                   "' continues a value that was never started: kept as a new one");
      }
      values.push_back(std::move(value));
    }
    Count("INFO_MULTI");
  }

  // A parameter value (int32_t or float) from a key/value body; false when rejected.
  bool ReadParameter(std::int64_t pos, std::span<const std::uint8_t> body, std::size_t start,
                     const char* what, std::string* name, double* value) {
    InfoValue info;
    if (!ReadKeyValue(pos, body, start, what, name, &info)) return false;
    if ((info.type != "int32_t" && info.type != "float") || !info.number) {
      Bad("parameter", pos,
          std::string(what) + " '" + *name + "' of type " + info.type +
              " (only int32_t and float are allowed): rejected");
      return false;
    }
    *value = *info.number;
    return true;
  }

  void HandleParameter(std::int64_t pos, std::span<const std::uint8_t> body) {
    std::string name;
    double value = 0.0;
    if (!ReadParameter(pos, body, 0, "PARAMETER", &name, &value)) return;
    if (in_definitions_) {
      contents_->initial_parameters[name] = value;
    } else {
      contents_->parameter_changes.push_back({pos, name, value, last_t_log_s_});
    }
    Count("PARAMETER");
  }

  void HandleDefaultParameter(std::int64_t pos, std::span<const std::uint8_t> body) {
    std::string name;
    double value = 0.0;
    const std::uint8_t default_types = body[0];
    if (!ReadParameter(pos, body, 1, "PARAMETER_DEFAULT", &name, &value)) return;
    if ((default_types & 0x03) == 0) {
      Bad("parameter", pos, "PARAMETER_DEFAULT '" + name + "' with no known default type bit");
      return;
    }
    if ((default_types & 0x01) != 0) contents_->system_default_parameters[name] = value;
    if ((default_types & 0x02) != 0) contents_->config_default_parameters[name] = value;
    Count("PARAMETER_DEFAULT");
  }

  void HandleSubscription(std::int64_t pos, std::span<const std::uint8_t> body) {
    in_definitions_ = false;
    Subscription sub;
    sub.multi_id = body[0];
    sub.msg_id = LoadLittleEndian<std::uint16_t>(body.data() + 1);
    sub.topic = std::string(AsText(body.subspan(3)));
    while (!sub.topic.empty() && sub.topic.back() == '\0') sub.topic.pop_back();
    sub.offset = pos;
    try {
      sub.size_bytes = contents_->formats.SizeBytes(sub.topic);
      sub.min_size_bytes = sub.size_bytes - contents_->formats.TrailingPaddingBytes(sub.topic);
      sub.usable = true;
    } catch (const FormatError& error) {
      sub.problem = error.what();
      warnings_->Add("subscription", Where(pos) + "subscription of '" + sub.topic + "' (msg_id " +
                                         std::to_string(sub.msg_id) +
                                         ") cannot be read: " + sub.problem +
                                         "; its DATA records are counted as bad records");
    }
    if (const auto old = contents_->subscriptions.find(sub.msg_id);
        old != contents_->subscriptions.end() && !old->second.removed) {
      warnings_->Add("subscription", Where(pos) + "msg_id " + std::to_string(sub.msg_id) +
                                         " subscribed again (was '" + old->second.topic +
                                         "'): the new subscription replaces it");
    }
    data_slots_.erase(sub.msg_id);
    contents_->subscriptions[sub.msg_id] = std::move(sub);
    Count("ADD_LOGGED_MSG");
  }

  void HandleUnsubscription(std::int64_t pos, std::span<const std::uint8_t> body) {
    const int msg_id = LoadLittleEndian<std::uint16_t>(body.data());
    const auto it = contents_->subscriptions.find(msg_id);
    if (it == contents_->subscriptions.end()) {
      warnings_->Add("subscription", Where(pos) + "REMOVE_LOGGED_MSG of unknown msg_id " +
                                         std::to_string(msg_id) + ": ignored");
    } else {
      it->second.removed = true;
    }
    Count("REMOVE_LOGGED_MSG");
  }

  void HandleData(std::int64_t pos, std::span<const std::uint8_t> body) {
    in_definitions_ = false;
    Subscription& sub = contents_->subscriptions.at(LoadLittleEndian<std::uint16_t>(body.data()));
    if (!sub.usable) {
      Bad("unusable subscription", pos,
          "DATA of '" + sub.topic + "' whose format cannot be read: skipped");
      return;
    }
    ++sub.records;
    const std::span<const std::uint8_t> record = body.subspan(2);
    DataSlot& slot = data_slots_[sub.msg_id];
    if (slot.count == nullptr) {
      const std::string name =
          sub.multi_id == 0 ? sub.topic : sub.topic + "[" + std::to_string(sub.multi_id) + "]";
      slot.count = &report_->messages_by_name[name];
      const Format* format = contents_->formats.Find(sub.topic);
      slot.timestamp_first = format != nullptr && format->fields.front().name == "timestamp" &&
                             format->fields.front().type == BasicType::kUint64;
    }
    ++*slot.count;
    ++report_->records_read;
    if (slot.timestamp_first && record.size() >= 8) {
      last_t_log_s_ = static_cast<double>(LoadLittleEndian<std::uint64_t>(record.data())) * 1e-6;
    }
    on_data_(sub, record, pos);
  }

  void HandleLogging(std::int64_t pos, std::uint8_t type, std::span<const std::uint8_t> body) {
    in_definitions_ = false;
    LoggedString logged;
    logged.offset = pos;
    const std::uint8_t level = body[0];
    logged.level = level >= '0' && level <= '7' ? level - '0' : level;
    std::size_t at = 1;
    if (type == 'C') {
      logged.tag = LoadLittleEndian<std::uint16_t>(body.data() + 1);
      at = 3;
    }
    logged.t_log_s = static_cast<double>(LoadLittleEndian<std::uint64_t>(body.data() + at)) * 1e-6;
    logged.text = std::string(AsText(body.subspan(at + 8)));
    contents_->logged_strings.push_back(std::move(logged));
    Count(type == 'C' ? "LOGGING_TAGGED" : "LOGGING");
  }

  void HandleDropout(std::int64_t pos, std::span<const std::uint8_t> body) {
    const int duration_ms = LoadLittleEndian<std::uint16_t>(body.data());
    contents_->dropouts.push_back({pos, duration_ms * 1e-3});
    warnings_->Add("dropout", Where(pos) + "dropout: the logger lost messages for " +
                                  std::to_string(duration_ms) + " ms");
    Count("DROPOUT");
  }

  std::span<const std::uint8_t> bytes_;
  std::int64_t size_;
  const std::string& source_;
  const DataHandler& on_data_;
  Contents* contents_;
  ReadReport* report_;
  WarningSink* warnings_;
  bool in_definitions_ = true;
  // Per msg_id: its messages_by_name entry, and whether its records start with the timestamp.
  struct DataSlot {
    std::int64_t* count = nullptr;
    bool timestamp_first = false;
  };
  std::map<int, DataSlot> data_slots_;
  double last_t_log_s_ = 0.0;
};

}  // namespace

void ParseUlog(std::span<const std::uint8_t> bytes, const std::string& source,
               const DataHandler& on_data, Contents* contents, ReadReport* report,
               WarningSink* warnings) {
  Parser(bytes, source, on_data, contents, report, warnings).Run();
}

}  // namespace boresight::ulog
