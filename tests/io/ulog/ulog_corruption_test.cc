// Broken ULog streams built byte by byte: what the reader repairs, skips and reports.
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../expect_input_error.h"
#include "io/ulog/ulog_reader.h"
#include "ulog_test_writer.h"

namespace boresight {
namespace {

using ulog::testing::Bytes;
using ulog::testing::UlogBuilder;

constexpr char kImuFormat[] =
    "sensor_combined:uint64_t timestamp;float[3] gyro_rad;uint32_t gyro_integral_dt;"
    "int32_t accelerometer_timestamp_relative;float[3] accelerometer_m_s2;"
    "uint32_t accelerometer_integral_dt;uint8_t accelerometer_clipping;uint8_t[3] _padding0;";
constexpr int kImuRecordBytes = 45;  // 48 less the trailing padding, which the writer leaves out

Bytes ImuRecord(std::uint64_t timestamp_us) {
  Bytes record;
  record.U64(timestamp_us).F32(0.01f).F32(-0.02f).F32(0.03f).U32(4000).I32(0);
  record.F32(0.1f).F32(0.2f).F32(-9.8f).U32(4000).U8(0);
  return record;
}

// A log with flag bits, the IMU format and a subscription (msg_id 0).
UlogBuilder StartLog() {
  UlogBuilder log;
  log.FlagBits(0).Format(kImuFormat).Subscribe(0, 0, "sensor_combined");
  return log;
}

bool HasWarning(const ReadReport& report, const std::string& part) {
  for (const std::string& warning : report.warnings) {
    if (warning.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(UlogCorruption, CleanSyntheticLogIsReadCompletely) {
  UlogBuilder log = StartLog();
  for (int i = 0; i < 5; ++i) log.Data(0, ImuRecord(1000000 + 4000 * i));
  log.Sync();
  const UlogLog read = ReadUlog(log.bytes(), "clean.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 5u);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 0);
  EXPECT_EQ(read.sensors.report.bad_records, 0);
  EXPECT_FALSE(read.sensors.report.truncated_tail);
  EXPECT_TRUE(read.sensors.report.warnings.empty());
  EXPECT_EQ(read.sensors.report.messages_by_name.at("SYNC"), 1);
  EXPECT_DOUBLE_EQ(read.sensors.imu[4].t_log_s, 1.016);
  EXPECT_FLOAT_EQ(read.sensors.imu[4].accel_in_imu_m_s2.z(), -9.8f);
}

TEST(UlogCorruption, TruncatedTailEndsTheData) {
  UlogBuilder log = StartLog();
  for (int i = 0; i < 3; ++i) log.Data(0, ImuRecord(1000000 + 4000 * i));
  const std::uint64_t last_offset = log.size();
  log.Data(0, ImuRecord(1012000));
  std::vector<std::uint8_t> bytes = log.bytes();
  bytes.resize(bytes.size() - 20);  // the last message loses 20 of its 50 bytes
  const UlogLog read = ReadUlog(bytes, "cut.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 3u);
  EXPECT_TRUE(read.sensors.report.truncated_tail);
  EXPECT_EQ(read.sensors.report.truncated_tail_offset, static_cast<std::int64_t>(last_offset));
  EXPECT_EQ(read.sensors.report.bad_records, 0);
  EXPECT_TRUE(HasWarning(read.sensors.report,
                         "cut.ulg: offset " + std::to_string(last_offset) + ": the file ends"));
}

TEST(UlogCorruption, GarbageIsSkippedAndCounted) {
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000));
  const std::uint64_t garbage_offset = log.size();
  std::vector<std::uint8_t> garbage;
  garbage.reserve(37);
  for (int i = 0; i < 37; ++i) garbage.push_back(static_cast<std::uint8_t>(0xE0 + (i * 7) % 31));
  log.Raw(garbage);
  log.Data(0, ImuRecord(1004000)).Data(0, ImuRecord(1008000));
  const UlogLog read = ReadUlog(log.bytes(), "garbage.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 3u);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 37);
  EXPECT_EQ(read.sensors.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(
      read.sensors.report,
      "garbage.ulg: offset " + std::to_string(garbage_offset) + ": garbage message type"));
  EXPECT_TRUE(HasWarning(read.sensors.report, "skipped 37 bytes to the next valid message"));
}

TEST(UlogCorruption, DataOfImpossibleSizeIsSkipped) {
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000));
  const std::uint64_t bad_offset = log.size();
  Bytes too_long = ImuRecord(1004000);
  too_long.Zeros(9);  // 54 bytes, the format allows 45 to 48
  log.Data(0, too_long);
  log.Data(0, ImuRecord(1008000));
  const UlogLog read = ReadUlog(log.bytes(), "size.ulg");
  ASSERT_EQ(read.sensors.imu.size(), 2u);
  EXPECT_DOUBLE_EQ(read.sensors.imu[1].t_log_s, 1.008);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 3 + 2 + kImuRecordBytes + 9);
  EXPECT_EQ(read.sensors.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(read.sensors.report, "offset " + std::to_string(bad_offset) +
                                                  ": DATA of sensor_combined with 54 bytes"));
}

TEST(UlogCorruption, UnknownMsgIdIsSkipped) {
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000)).Data(99, ImuRecord(1004000)).Data(0, ImuRecord(1008000));
  const UlogLog read = ReadUlog(log.bytes(), "id.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 2u);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 3 + 2 + kImuRecordBytes);
  EXPECT_EQ(read.sensors.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(read.sensors.report, "DATA with unknown msg_id 99"));
}

TEST(UlogCorruption, UnknownButWellFramedTypeIsIgnored) {
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000));
  log.Message('X', {1, 2, 3, 4, 5});
  log.Data(0, ImuRecord(1004000));
  const UlogLog read = ReadUlog(log.bytes(), "future.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 2u);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 0);
  EXPECT_EQ(read.sensors.report.bad_records, 0);
  EXPECT_EQ(read.sensors.report.messages_by_name.at("unknown type 'X'"), 1);
  EXPECT_TRUE(HasWarning(read.sensors.report, "message of unknown type 'X' (5 bytes) ignored"));
}

TEST(UlogCorruption, SyncWithWrongMagicIsSkipped) {
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000));
  log.Message('S', {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x13});
  log.Data(0, ImuRecord(1004000)).Sync();
  const UlogLog read = ReadUlog(log.bytes(), "sync.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 2u);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 11);
  EXPECT_TRUE(HasWarning(read.sensors.report, "SYNC message with wrong magic"));
  EXPECT_EQ(read.sensors.report.messages_by_name.at("SYNC"), 1);
}

TEST(UlogCorruption, RejectsWhatIsNoULogOrUnknownIncompatibleFlags) {
  const std::vector<std::uint8_t> short_file = {0x55, 0x4C, 0x6F, 0x67};
  EXPECT_TRUE(ThrowsInputError([&] { ReadUlog(short_file, "short.ulg"); }, "short.ulg", 0, "",
                               "shorter than the 16-byte ULog header"));
  std::vector<std::uint8_t> wrong_magic = StartLog().bytes();
  wrong_magic[1] = 'X';
  EXPECT_TRUE(ThrowsInputError([&] { ReadUlog(wrong_magic, "magic.ulg"); }, "magic.ulg", 0,
                               "offset 0", "not a ULog file"));
  UlogBuilder flags;
  flags.FlagBits(0x01, 0, 0, 0, /*incompat1=*/0x04).Format(kImuFormat);
  EXPECT_TRUE(ThrowsInputError([&] { ReadUlog(flags.bytes(), "flags.ulg"); }, "flags.ulg", 0,
                               "offset 16", "unknown incompatible flag bits"));
  UlogBuilder bit1;
  bit1.FlagBits(0x02).Format(kImuFormat);
  EXPECT_THROW(ReadUlog(bit1.bytes(), "bit1.ulg"), InputError);
}

TEST(UlogCorruption, AppendedDataAfterACutMessage) {
  // The main data section stops in the middle of a message (a crash); data is appended after it
  // and the flag bits point at it.
  UlogBuilder log = StartLog();
  log.Data(0, ImuRecord(1000000));
  const std::uint64_t cut_offset = log.size();
  UlogBuilder whole_message;
  whole_message.Data(0, ImuRecord(1004000));
  const std::vector<std::uint8_t> message(whole_message.bytes().begin() + 16,
                                          whole_message.bytes().end());
  log.Raw(std::vector<std::uint8_t>(message.begin(), message.begin() + 30));  // 30 of 50 bytes
  const std::uint64_t appended_offset = log.size();
  log.Data(0, ImuRecord(2000000)).Data(0, ImuRecord(2004000));
  // Patch the first appended offset (flag bits body starts at 16 + 3; offsets at +16).
  std::vector<std::uint8_t>& bytes = log.mutable_bytes();
  bytes[19 + 8] = 0x01;  // DATA_APPENDED
  for (int i = 0; i < 8; ++i) {
    bytes[19 + 16 + i] = static_cast<std::uint8_t>(appended_offset >> (8 * i));
  }
  const UlogLog read = ReadUlog(bytes, "appended.ulg");
  ASSERT_EQ(read.contents.appended_offsets.size(), 1u);
  EXPECT_EQ(read.contents.appended_offsets[0], static_cast<std::int64_t>(appended_offset));
  ASSERT_EQ(read.sensors.imu.size(), 3u);
  EXPECT_DOUBLE_EQ(read.sensors.imu[1].t_log_s, 2.0);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 30);
  EXPECT_FALSE(read.sensors.report.truncated_tail);
  EXPECT_TRUE(HasWarning(read.sensors.report,
                         "offset " + std::to_string(cut_offset) +
                             ": message cut off by the data appended at offset " +
                             std::to_string(appended_offset) + ": 30 bytes discarded"));
  EXPECT_TRUE(HasWarning(read.sensors.report, "appended data section 1 of 1, 100 bytes"));
}

TEST(UlogCorruption, ImpossibleAppendedOffsetsAreIgnored) {
  UlogBuilder log;
  log.FlagBits(0x01, 1u << 30).Format(kImuFormat).Subscribe(0, 0, "sensor_combined");
  log.Data(0, ImuRecord(1000000));
  const UlogLog read = ReadUlog(log.bytes(), "offsets.ulg");
  EXPECT_TRUE(read.contents.appended_offsets.empty());
  EXPECT_EQ(read.sensors.imu.size(), 1u);
  EXPECT_TRUE(HasWarning(read.sensors.report, "appended offset 1073741824 is not after"));
  EXPECT_TRUE(HasWarning(read.sensors.report, "DATA_APPENDED is set but no usable"));
}

TEST(UlogCorruption, SubscriptionWithoutFormatMakesBadRecords) {
  UlogBuilder log = StartLog();
  log.Subscribe(1, 0, "not_defined");
  log.Data(1, Bytes().U64(5).U32(7)).Data(1, Bytes().U64(6).U32(7)).Data(0, ImuRecord(1000000));
  const UlogLog read = ReadUlog(log.bytes(), "missing.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 1u);
  EXPECT_EQ(read.sensors.report.bad_records, 2);
  EXPECT_EQ(read.sensors.report.bytes_skipped, 0);
  EXPECT_FALSE(read.contents.subscriptions.at(1).usable);
  EXPECT_TRUE(HasWarning(read.sensors.report, "subscription of 'not_defined' (msg_id 1)"));
}

TEST(UlogCorruption, InvalidAccelerometerTimeAndBadFormatText) {
  UlogBuilder log;
  log.FlagBits(0).Format(kImuFormat).Format("broken:uint8_t[x] y;");
  log.Subscribe(0, 0, "sensor_combined");
  Bytes invalid;
  invalid.U64(1000000).F32(0).F32(0).F32(0).U32(0).I32(0x7fffffff);
  invalid.F32(0).F32(0).F32(0).U32(0).U8(0);
  log.Data(0, invalid).Data(0, ImuRecord(1004000));
  const UlogLog read = ReadUlog(log.bytes(), "values.ulg");
  EXPECT_EQ(read.sensors.imu.size(), 1u);
  EXPECT_EQ(read.sensors.report.bad_records, 2);  // the bad FORMAT and the IMU record
  EXPECT_TRUE(HasWarning(read.sensors.report, "bad FORMAT: format 'broken'"));
  EXPECT_TRUE(HasWarning(read.sensors.report, "accelerometer_timestamp_relative is the invalid"));
}

TEST(UlogCorruption, WarningsAreCappedButCounted) {
  UlogBuilder log = StartLog();
  for (int i = 0; i < 30; ++i) log.Dropout(static_cast<std::uint16_t>(10 + i));
  UlogReadOptions options;
  options.max_warnings_per_kind = 5;
  const UlogLog read = ReadUlog(log.bytes(), "dropouts.ulg", options);
  EXPECT_EQ(read.contents.dropouts.size(), 30u);
  EXPECT_DOUBLE_EQ(read.contents.dropouts[29].duration_s, 0.039);
  ASSERT_EQ(read.sensors.report.warnings.size(), 6u);
  EXPECT_EQ(read.sensors.report.warnings.back(),
            "dropout: 25 more warnings of this kind not listed");
}

TEST(UlogCorruption, StreamAndBytesGiveTheSameResult) {
  UlogBuilder log = StartLog();
  for (int i = 0; i < 4; ++i) log.Data(0, ImuRecord(1000000 + 4000 * i));
  std::istringstream in(std::string(log.bytes().begin(), log.bytes().end()));
  const UlogLog from_stream = ReadUlog(in, "stream.ulg");
  const UlogLog from_bytes = ReadUlog(log.bytes(), "stream.ulg");
  ASSERT_EQ(from_stream.sensors.imu.size(), 4u);
  EXPECT_EQ(from_stream.sensors.report.bytes_read, from_bytes.sensors.report.bytes_read);
  EXPECT_EQ(from_stream.sensors.imu[3].t_log_s, from_bytes.sensors.imu[3].t_log_s);
  EXPECT_TRUE(ThrowsInputError([] { ReadUlogFile("/nonexistent/x.ulg"); }, "/nonexistent/x.ulg", 0,
                               "", "no such file"));
}

}  // namespace
}  // namespace boresight
