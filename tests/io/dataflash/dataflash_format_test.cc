#include "io/dataflash/dataflash_format.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "io/dataflash/dataflash_record.h"

namespace boresight::dataflash {
namespace {

TEST(DataflashFormatTest, FieldSizesAndScales) {
  EXPECT_EQ(FieldSizeBytes('b'), 1);
  EXPECT_EQ(FieldSizeBytes('M'), 1);
  EXPECT_EQ(FieldSizeBytes('c'), 2);
  EXPECT_EQ(FieldSizeBytes('g'), 2);
  EXPECT_EQ(FieldSizeBytes('L'), 4);
  EXPECT_EQ(FieldSizeBytes('n'), 4);
  EXPECT_EQ(FieldSizeBytes('Q'), 8);
  EXPECT_EQ(FieldSizeBytes('N'), 16);
  EXPECT_EQ(FieldSizeBytes('Z'), 64);
  EXPECT_EQ(FieldSizeBytes('a'), 64);
  EXPECT_EQ(FieldSizeBytes('x'), 0);
  EXPECT_DOUBLE_EQ(FormatCharScale('c'), 0.01);
  EXPECT_DOUBLE_EQ(FormatCharScale('E'), 0.01);
  EXPECT_DOUBLE_EQ(FormatCharScale('L'), 1e-7);
  EXPECT_DOUBLE_EQ(FormatCharScale('h'), 1.0);
  EXPECT_DOUBLE_EQ(*StandardMultiplier('F'), 1e-6);
  EXPECT_DOUBLE_EQ(*StandardMultiplier('G'), 1e-7);
  EXPECT_FALSE(StandardMultiplier('-').has_value());
  EXPECT_FALSE(StandardMultiplier('?').has_value());
}

TEST(DataflashFormatTest, CurrentImuDefinitionHasArduPilotLengthAndOffsets) {
  std::string reason;
  const auto imu =
      MakeMessageFormat(130, 54, "IMU", "QBffffffIIfBBHH",
                        "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz", &reason);
  ASSERT_TRUE(imu.has_value()) << reason;
  EXPECT_EQ(imu->offset_bytes[0], 3);    // TimeUS after the header
  EXPECT_EQ(imu->offset_bytes[1], 11);   // I
  EXPECT_EQ(imu->offset_bytes[2], 12);   // GyrX
  EXPECT_EQ(imu->offset_bytes[14], 52);  // AHz, the last uint16
  EXPECT_EQ(imu->FindColumn("AccZ"), 7);
  EXPECT_EQ(imu->FindColumn("Nope"), -1);
  // GPS (51 bytes) and GPA (39 bytes) of ArduPilot 4.x.
  EXPECT_TRUE(MakeMessageFormat(131, 51, "GPS", "QBBIHBcLLeffffB",
                                "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U",
                                &reason));
  EXPECT_TRUE(MakeMessageFormat(132, 39, "GPA", "QBCCCCfBIHeHH",
                                "TimeUS,I,VDop,HAcc,VAcc,SAcc,YAcc,VV,SMS,Delta,AEl,RTCMFU,RTCMFD",
                                &reason));
}

TEST(DataflashFormatTest, RejectsInconsistentDefinitions) {
  std::string reason;
  EXPECT_FALSE(MakeMessageFormat(130, 53, "IMU", "QBffffffIIfBBHH",
                                 "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz",
                                 &reason));
  EXPECT_NE(reason.find("length 53"), std::string::npos) << reason;
  EXPECT_FALSE(MakeMessageFormat(130, 12, "X", "Qx", "A,B", &reason));
  EXPECT_NE(reason.find("unknown character 'x'"), std::string::npos) << reason;
  EXPECT_FALSE(MakeMessageFormat(130, 12, "X", "QB", "A", &reason));
  EXPECT_NE(reason.find("2 fields but 1 column"), std::string::npos) << reason;
  EXPECT_FALSE(MakeMessageFormat(130, 3, "X", "", "", &reason));
  EXPECT_FALSE(MakeMessageFormat(130, 12, "", "Q", "A", &reason));
}

TEST(DataflashFormatTest, FixedTextStopsAtNulOrFieldEnd) {
  const std::uint8_t padded[4] = {'I', 'M', 'U', 0};
  EXPECT_EQ(FixedText(padded, 4), "IMU");
  const std::uint8_t full[4] = {'G', 'P', 'S', '2'};
  EXPECT_EQ(FixedText(full, 4), "GPS2");
}

TEST(DataflashFormatTest, HalfFloatKnownValues) {
  EXPECT_EQ(HalfToDouble(0x3C00), 1.0);
  EXPECT_EQ(HalfToDouble(0xC000), -2.0);
  EXPECT_EQ(HalfToDouble(0x3555), 0.333251953125);
  EXPECT_EQ(HalfToDouble(0x0001), std::ldexp(1.0, -24));  // smallest subnormal
  EXPECT_TRUE(std::isinf(HalfToDouble(0x7C00)));
  EXPECT_TRUE(std::isnan(HalfToDouble(0x7E00)));
}

TEST(DataflashFormatTest, BinaryFieldsScaleByFormatCharacterOnly) {
  std::string reason;
  const auto format = *MakeMessageFormat(140, 3 + 2 + 4 + 2, "T", "cLh", "A,B,C", &reason);
  std::uint8_t record[11] = {0xA3, 0x95, 140};
  const std::int16_t a = -1234;
  const std::int32_t b = 473769123;
  const std::int16_t c = 215;
  std::memcpy(record + 3, &a, 2);
  std::memcpy(record + 5, &b, 4);
  std::memcpy(record + 9, &c, 2);
  const RecordFields fields = RecordFields::FromBinary(record);
  EXPECT_DOUBLE_EQ(fields.Number(MakeSlot(format, 0, 1.0)), -12.34);
  EXPECT_DOUBLE_EQ(fields.Number(MakeSlot(format, 1, 1.0)), 47.3769123);
  EXPECT_DOUBLE_EQ(fields.Number(MakeSlot(format, 2, 1e-3)), 0.215);  // milligauss -> gauss
  EXPECT_TRUE(std::isnan(fields.Number(MakeSlot(format, -1, 1.0))));
}

}  // namespace
}  // namespace boresight::dataflash
