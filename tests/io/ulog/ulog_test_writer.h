// Test helper: builds small ULog byte streams message by message (little-endian), so that the
// reader can be tested on exact, known content and on deliberately broken files.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace boresight::ulog::testing {

static_assert(std::endian::native == std::endian::little, "Bytes writes the host's byte order");

// The bytes of one record or message body, appended field by field.
class Bytes {
 public:
  template <typename T>
  Bytes& Put(T value) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    data_.insert(data_.end(), raw, raw + sizeof(T));
    return *this;
  }
  Bytes& U8(std::uint8_t v) { return Put(v); }
  Bytes& I8(std::int8_t v) { return Put(v); }
  Bytes& U16(std::uint16_t v) { return Put(v); }
  Bytes& I32(std::int32_t v) { return Put(v); }
  Bytes& U32(std::uint32_t v) { return Put(v); }
  Bytes& U64(std::uint64_t v) { return Put(v); }
  Bytes& F32(float v) { return Put(v); }
  Bytes& F64(double v) { return Put(v); }
  Bytes& Text(std::string_view text) {
    data_.insert(data_.end(), text.begin(), text.end());
    return *this;
  }
  Bytes& Zeros(int count) {
    data_.insert(data_.end(), static_cast<std::size_t>(count), 0);
    return *this;
  }
  [[nodiscard]] const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  std::vector<std::uint8_t> data_;
};

// A whole ULog file: header, then messages in the order they are added.
class UlogBuilder {
 public:
  explicit UlogBuilder(int version = 1, std::uint64_t start_us = 1000) : bytes_(16, 0) {
    const std::uint8_t magic[] = {0x55, 0x4C, 0x6F, 0x67, 0x01, 0x12, 0x35};
    std::memcpy(bytes_.data(), magic, sizeof(magic));
    bytes_[7] = static_cast<std::uint8_t>(version);
    for (int i = 0; i < 8; ++i) bytes_[8 + i] = static_cast<std::uint8_t>(start_us >> (8 * i));
  }

  UlogBuilder& Message(char type, const std::vector<std::uint8_t>& body) {
    Bytes header;
    header.U16(static_cast<std::uint16_t>(body.size())).U8(static_cast<std::uint8_t>(type));
    Append(header.data());
    Append(body);
    return *this;
  }
  UlogBuilder& FlagBits(std::uint8_t incompat0, std::uint64_t a0 = 0, std::uint64_t a1 = 0,
                        std::uint64_t a2 = 0, std::uint8_t incompat1 = 0) {
    Bytes body;
    body.Zeros(8).U8(incompat0).U8(incompat1).Zeros(6).U64(a0).U64(a1).U64(a2);
    return Message('B', body.data());
  }
  UlogBuilder& Format(std::string_view text) { return Message('F', Bytes().Text(text).data()); }
  UlogBuilder& Info(std::string_view key, const std::vector<std::uint8_t>& value) {
    Bytes body;
    body.U8(static_cast<std::uint8_t>(key.size())).Text(key);
    std::vector<std::uint8_t> all = body.data();
    all.insert(all.end(), value.begin(), value.end());
    return Message('I', all);
  }
  UlogBuilder& InfoText(const std::string& name, std::string_view value) {
    return Info("char[" + std::to_string(value.size()) + "] " + name, Bytes().Text(value).data());
  }
  UlogBuilder& InfoMulti(bool is_continued, const std::string& name, std::string_view value) {
    const std::string key = "char[" + std::to_string(value.size()) + "] " + name;
    Bytes body;
    body.U8(is_continued ? 1 : 0).U8(static_cast<std::uint8_t>(key.size())).Text(key).Text(value);
    return Message('M', body.data());
  }
  UlogBuilder& ParameterFloat(const std::string& name, float value) {
    const std::string key = "float " + name;
    Bytes body;
    body.U8(static_cast<std::uint8_t>(key.size())).Text(key).F32(value);
    return Message('P', body.data());
  }
  UlogBuilder& ParameterInt32(const std::string& name, std::int32_t value) {
    const std::string key = "int32_t " + name;
    Bytes body;
    body.U8(static_cast<std::uint8_t>(key.size())).Text(key).I32(value);
    return Message('P', body.data());
  }
  UlogBuilder& DefaultFloat(std::uint8_t default_types, const std::string& name, float value) {
    const std::string key = "float " + name;
    Bytes body;
    body.U8(default_types).U8(static_cast<std::uint8_t>(key.size())).Text(key).F32(value);
    return Message('Q', body.data());
  }
  UlogBuilder& Subscribe(std::uint16_t msg_id, std::uint8_t multi_id, std::string_view topic) {
    return Message('A', Bytes().U8(multi_id).U16(msg_id).Text(topic).data());
  }
  UlogBuilder& Unsubscribe(std::uint16_t msg_id) {
    return Message('R', Bytes().U16(msg_id).data());
  }
  UlogBuilder& Data(std::uint16_t msg_id, const Bytes& record) {
    Bytes body;
    body.U16(msg_id);
    std::vector<std::uint8_t> all = body.data();
    all.insert(all.end(), record.data().begin(), record.data().end());
    return Message('D', all);
  }
  UlogBuilder& Logging(char level, std::uint64_t timestamp_us, std::string_view text) {
    return Message(
        'L', Bytes().U8(static_cast<std::uint8_t>(level)).U64(timestamp_us).Text(text).data());
  }
  UlogBuilder& LoggingTagged(char level, std::uint16_t tag, std::uint64_t timestamp_us,
                             std::string_view text) {
    return Message(
        'C',
        Bytes().U8(static_cast<std::uint8_t>(level)).U16(tag).U64(timestamp_us).Text(text).data());
  }
  UlogBuilder& Sync() { return Message('S', {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12}); }
  UlogBuilder& Dropout(std::uint16_t duration_ms) {
    return Message('O', Bytes().U16(duration_ms).data());
  }
  UlogBuilder& Raw(const std::vector<std::uint8_t>& raw) {
    Append(raw);
    return *this;
  }

  // Current size, i.e. the offset of the next message.
  [[nodiscard]] std::uint64_t size() const { return bytes_.size(); }
  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& mutable_bytes() { return bytes_; }

 private:
  void Append(const std::vector<std::uint8_t>& more) {
    bytes_.insert(bytes_.end(), more.begin(), more.end());
  }
  std::vector<std::uint8_t> bytes_;
};

}  // namespace boresight::ulog::testing
