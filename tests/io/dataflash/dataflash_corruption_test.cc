// Damaged binary logs: each kind of damage gives the expected samples and the expected report.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dataflash_test_logs.h"
#include "io/dataflash/dataflash_binary_reader.h"
#include "io/dataflash/dataflash_encoder.h"
#include "io/input_error.h"

namespace boresight {
namespace {

using testing::HasWarning;
using testing::MakeImuLog;
using testing::Warnings;

constexpr int kImuBytes = 54;

std::vector<std::uint8_t> Insert(std::vector<std::uint8_t> bytes, std::int64_t at,
                                 const std::vector<std::uint8_t>& inserted) {
  bytes.insert(bytes.begin() + at, inserted.begin(), inserted.end());
  return bytes;
}

// Gyro x of the records, which identifies them (0.01 * k).
std::vector<int> RecordNumbers(const SensorLog& log) {
  std::vector<int> numbers;
  for (const ImuSample& s : log.imu) {
    numbers.push_back(static_cast<int>(std::lround(s.gyro_in_imu_rad_s.x() * 100.0)));
  }
  return numbers;
}

TEST(DataflashCorruptionTest, GarbageBurstInTheMiddleIsSkippedAndCounted) {
  std::vector<std::int64_t> offsets;
  const std::vector<std::uint8_t> clean = MakeImuLog(10, &offsets);
  // 40 bytes of garbage, with a false header `A3 95 <IMU>` inside that the look-ahead rejects.
  std::vector<std::uint8_t> garbage(40, 0x5A);
  garbage[7] = 0xA3;
  garbage[8] = 0x95;
  garbage[9] = 130;
  const std::int64_t at = offsets[5];
  const SensorLog log = ReadDataflashBinary(Insert(clean, at, garbage), "burst.bin");
  EXPECT_EQ(RecordNumbers(log), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(log.report.bytes_skipped, 40);
  EXPECT_EQ(log.report.bad_records, 0);
  EXPECT_FALSE(log.report.truncated_tail);
  ASSERT_EQ(log.report.warnings.size(), 1u) << Warnings(log.report);
  EXPECT_EQ(log.report.warnings[0],
            "burst.bin: offset " + std::to_string(at) +
                ": skipped 40 bytes: no record header, resynchronised at offset " +
                std::to_string(at + 40));
}

TEST(DataflashCorruptionTest, CutRecordIsRejectedAndTheNextOneFound) {
  std::vector<std::int64_t> offsets;
  std::vector<std::uint8_t> bytes = MakeImuLog(10, &offsets);
  // Record 4 loses 10 bytes of its payload.
  const std::int64_t cut = offsets[4];
  bytes.erase(bytes.begin() + cut + 20, bytes.begin() + cut + 30);
  const SensorLog log = ReadDataflashBinary(bytes, "cut.bin");
  EXPECT_EQ(RecordNumbers(log), (std::vector<int>{0, 1, 2, 3, 5, 6, 7, 8, 9}));
  EXPECT_EQ(log.report.bad_records, 1);
  EXPECT_EQ(log.report.bytes_skipped, kImuBytes - 10);
  EXPECT_TRUE(HasWarning(log.report,
                         "offset " + std::to_string(cut) + ": skipped 44 bytes: cut IMU record"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, TruncatedTailIsTheEndOfDataWithItsOffset) {
  std::vector<std::int64_t> offsets;
  std::vector<std::uint8_t> bytes = MakeImuLog(6, &offsets);
  bytes.resize(static_cast<std::size_t>(offsets[5] + 20));
  const SensorLog log = ReadDataflashBinary(bytes, "tail.bin");
  EXPECT_EQ(log.imu.size(), 5u);
  EXPECT_TRUE(log.report.truncated_tail);
  EXPECT_EQ(log.report.truncated_tail_offset, offsets[5]);
  EXPECT_EQ(log.report.bytes_skipped, 20);
  EXPECT_EQ(log.report.bad_records, 0);
  EXPECT_TRUE(HasWarning(log.report, "offset " + std::to_string(offsets[5]) +
                                         ": truncated tail: the input ends 20 bytes into IMU"))
      << Warnings(log.report);

  // Cut inside the header of the last record (only `A3` left).
  bytes.resize(static_cast<std::size_t>(offsets[5] + 1));
  const SensorLog header_cut = ReadDataflashBinary(bytes, "tail.bin");
  EXPECT_EQ(header_cut.imu.size(), 5u);
  EXPECT_TRUE(header_cut.report.truncated_tail);
  EXPECT_EQ(header_cut.report.truncated_tail_offset, offsets[5]);
}

TEST(DataflashCorruptionTest, BlocksOfZeroBytesAreSkipped) {
  std::vector<std::int64_t> offsets;
  const std::vector<std::uint8_t> clean = MakeImuLog(8, &offsets);
  const SensorLog log =
      ReadDataflashBinary(Insert(clean, offsets[3], std::vector<std::uint8_t>(512, 0)), "z.bin");
  EXPECT_EQ(log.imu.size(), 8u);
  EXPECT_EQ(log.report.bytes_skipped, 512);
  EXPECT_TRUE(HasWarning(log.report,
                         "offset " + std::to_string(offsets[3]) + ": skipped 512 bytes: all zero"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, UnknownMessageTypeIsSkippedAndNamed) {
  std::vector<std::int64_t> offsets;
  const std::vector<std::uint8_t> clean = MakeImuLog(4, &offsets);
  const std::vector<std::uint8_t> unknown = {0xA3, 0x95, 200, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const SensorLog log = ReadDataflashBinary(Insert(clean, offsets[2], unknown), "u.bin");
  EXPECT_EQ(log.imu.size(), 4u);
  EXPECT_EQ(log.report.bytes_skipped, 13);
  EXPECT_TRUE(HasWarning(log.report, "skipped 13 bytes: message type 200 has no FMT definition"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, GarbageAtBothEndsIsReported) {
  std::vector<std::int64_t> offsets;
  std::vector<std::uint8_t> bytes = MakeImuLog(3, &offsets);
  bytes.insert(bytes.end(), {0xFF, 0xFF, 0xFF, 0x01, 0x02});
  bytes.insert(bytes.begin(), {0x00, 0x13, 0x37});
  const SensorLog log = ReadDataflashBinary(bytes, "ends.bin");
  EXPECT_EQ(log.imu.size(), 3u);
  EXPECT_EQ(log.report.bytes_skipped, 8);
  EXPECT_FALSE(log.report.truncated_tail);
  EXPECT_TRUE(HasWarning(log.report, "ends.bin: offset 0: skipped 3 bytes"));
  EXPECT_TRUE(
      HasWarning(log.report, "skipped 5 bytes: no record header, up to the end of the data"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, FmtRedefiningATypeTakesEffectWithAWarning) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(140, "ATT", "QccC", "TimeUS,Roll,Pitch,Yaw");  // centidegrees
  e.Begin(140).Number(1e6).Number(12.34).Number(-5.5).Number(359.99).Finish();
  const std::int64_t redefinition = static_cast<std::int64_t>(bytes.size());
  e.Define(140, "ATT", "Qfff", "TimeUS,Roll,Pitch,Yaw");  // float degrees
  e.Begin(140).Number(2e6).Number(-1.25).Number(2.5).Number(90.0).Finish();
  const SensorLog log = ReadDataflashBinary(bytes, "redef.bin");
  ASSERT_EQ(log.onboard_attitude.size(), 2u);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.roll_rad, 12.34 * testing::kDeg, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[0].ned_from_imu.yaw_rad, 359.99 * testing::kDeg, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[1].ned_from_imu.roll_rad, -1.25 * testing::kDeg, 1e-12);
  EXPECT_NEAR(log.onboard_attitude[1].ned_from_imu.yaw_rad, 90.0 * testing::kDeg, 1e-12);
  EXPECT_EQ(log.report.messages_by_name.at("ATT"), 2);
  ASSERT_EQ(log.report.warnings.size(), 1u) << Warnings(log.report);
  EXPECT_EQ(log.report.warnings[0],
            "redef.bin: offset " + std::to_string(redefinition) +
                ": FMT redefines type 140: was ATT 'QccC' (17 bytes), now ATT 'Qfff' (23 bytes); "
                "later records use the new definition");
}

TEST(DataflashCorruptionTest, InvalidFmtIsABadRecord) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  // An FMT record whose length does not match its format, written field by field.
  e.Begin(128).Number(150).Number(20).Text("BAD").Text("QB").Text("TimeUS,X").Finish();
  const SensorLog log = ReadDataflashBinary(bytes, "fmt.bin");
  EXPECT_EQ(log.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(log.report, "offset 89: FMT for type 150 (BAD): length 20 does not match"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, NonFiniteValuesRejectTheRecord) {
  std::vector<std::uint8_t> bytes;
  dataflash::DataflashEncoder e(&bytes);
  e.WriteFmtOfFmt();
  e.Define(141, "MAG", "Qhhh", "TimeUS,MagX,MagY,MagZ");
  e.Define(142, "ATT", "Qfff", "TimeUS,Roll,Pitch,Yaw");
  e.Begin(142).Number(1e6).Number(std::nan("")).Number(0).Number(0).Finish();
  e.Begin(142).Number(2e6).Number(1).Number(0).Number(0).Finish();
  const SensorLog log = ReadDataflashBinary(bytes, "nan.bin");
  EXPECT_EQ(log.onboard_attitude.size(), 1u);
  EXPECT_EQ(log.report.bad_records, 1);
  EXPECT_TRUE(HasWarning(log.report, "ATT: column(s) Roll not a finite number"))
      << Warnings(log.report);
}

TEST(DataflashCorruptionTest, EmptyOrRecordlessInputThrows) {
  EXPECT_THROW(ReadDataflashBinary({}, "empty.bin"), InputError);
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  try {
    ReadDataflashBinary(text, "hello.bin");
    FAIL() << "nothing thrown";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "hello.bin");
    EXPECT_NE(error.reason().find("no DataFlash record found in 5 bytes"), std::string::npos);
  }
}

TEST(DataflashCorruptionTest, WarningListIsCappedButCountsStayExact) {
  std::vector<std::int64_t> offsets;
  std::vector<std::uint8_t> bytes = MakeImuLog(30, &offsets);
  // Garbage after every 2nd record: 15 skipped runs.
  for (int k = 28; k >= 0; k -= 2) {
    bytes = Insert(bytes, offsets[static_cast<std::size_t>(k) + 1], {0x01, 0x02, 0x03});
  }
  DataflashReadOptions options;
  options.max_listed_warnings = 4;
  const SensorLog log = ReadDataflashBinary(bytes, "many.bin", options);
  EXPECT_EQ(log.imu.size(), 30u);
  EXPECT_EQ(log.report.bytes_skipped, 45);
  ASSERT_EQ(log.report.warnings.size(), 5u);
  EXPECT_EQ(log.report.warnings.back(),
            "many.bin: 11 more warnings not listed (max_listed_warnings = 4)");
}

}  // namespace
}  // namespace boresight
