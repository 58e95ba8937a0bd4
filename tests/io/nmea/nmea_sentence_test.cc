#include "io/nmea/nmea_sentence.h"

#include <string>

#include <gtest/gtest.h>

namespace boresight {
namespace {

// A real line of gpsd's bundg_zeus_9.log; its checksum 4B is valid.
constexpr char kGga[] = "$GPGGA,094736,5251.0094,N,00518.8172,E,1,12,0.60,-4,M,46.8,M,,*4B";

TEST(NmeaSentenceTest, ChecksumIsXorBetweenDollarAndStar) {
  EXPECT_EQ(NmeaChecksum(""), 0);
  EXPECT_EQ(NmeaChecksum("A"), 0x41);
  EXPECT_EQ(NmeaChecksum("AB"), 0x41 ^ 0x42);
  const std::string text = kGga;
  EXPECT_EQ(NmeaChecksum(text.substr(1, text.size() - 4)), 0x4B);
}

TEST(NmeaSentenceTest, FramesFieldsAndKeepsEmptyOnes) {
  NmeaSentence sentence;
  ASSERT_EQ(FrameNmeaSentence(kGga, &sentence), NmeaFrameStatus::kOk);
  EXPECT_EQ(sentence.address, "GPGGA");
  EXPECT_EQ(sentence.talker, "GP");
  EXPECT_EQ(sentence.type, "GGA");
  ASSERT_EQ(sentence.fields.size(), 14u);
  EXPECT_EQ(sentence.Field(1), "094736");
  EXPECT_EQ(sentence.Field(9), "-4");
  EXPECT_EQ(sentence.Field(11), "46.8");
  EXPECT_TRUE(sentence.Field(13).empty());
  EXPECT_TRUE(sentence.Field(14).empty());
  EXPECT_TRUE(sentence.Field(15).empty());  // beyond the end
  EXPECT_TRUE(sentence.Field(0).empty());
}

TEST(NmeaSentenceTest, IgnoresTrailingCrLfAndSpaces) {
  NmeaSentence sentence;
  EXPECT_EQ(FrameNmeaSentence(std::string(kGga) + " \r\n", &sentence), NmeaFrameStatus::kOk);
}

TEST(NmeaSentenceTest, ProprietaryAndEncapsulatedAddresses) {
  NmeaSentence sentence;
  ASSERT_EQ(FrameNmeaSentence(WithNmeaChecksum("PTNTHPR,85.2,N,19.5,N,-2.6,N"), &sentence),
            NmeaFrameStatus::kOk);
  EXPECT_EQ(sentence.talker, "PTNT");
  EXPECT_EQ(sentence.type, "PTNTHPR");
  EXPECT_EQ(sentence.Field(5), "-2.6");
  // A real AIS line of saab-r4.log: '!' start, talker AI.
  ASSERT_EQ(FrameNmeaSentence("!AIVDO,1,1,,B,13`kvwO005wJnb0Lfo:@7P8F05`L,0*5B", &sentence),
            NmeaFrameStatus::kOk);
  EXPECT_EQ(sentence.talker, "AI");
  EXPECT_EQ(sentence.type, "VDO");
}

TEST(NmeaSentenceTest, ReportsBadChecksumWithBothValues) {
  NmeaSentence sentence;
  // From exiftool's Geotag2.log: 6E given, 69 computed.
  ASSERT_EQ(FrameNmeaSentence("$PTNTHPR,254.7,N,-1.7,N,-12.1,N,A*6E", &sentence),
            NmeaFrameStatus::kBadChecksum);
  EXPECT_EQ(sentence.checksum_given, 0x6E);
  EXPECT_EQ(sentence.checksum_computed, 0x69);
  EXPECT_FALSE(sentence.checksum_ok());
  EXPECT_EQ(sentence.Field(1), "254.7");
}

TEST(NmeaSentenceTest, LowerCaseHexIsAccepted) {
  NmeaSentence sentence;
  EXPECT_EQ(FrameNmeaSentence("$GPHDT,274.07,T*03", &sentence), NmeaFrameStatus::kOk);
  EXPECT_EQ(FrameNmeaSentence("$GPHDT,,T*1b", &sentence), NmeaFrameStatus::kOk);
}

TEST(NmeaSentenceTest, RejectsCutGarbageAndMalformed) {
  NmeaSentence sentence;
  EXPECT_EQ(FrameNmeaSentence("$GPGGA,094736,5251.0094,N,005", &sentence),
            NmeaFrameStatus::kNoChecksum);
  EXPECT_EQ(FrameNmeaSentence("$GPHDT,274.07,T*0", &sentence), NmeaFrameStatus::kNoChecksum);
  EXPECT_EQ(FrameNmeaSentence("$GPHDT,274.07,T*0G", &sentence), NmeaFrameStatus::kNoChecksum);
  EXPECT_EQ(FrameNmeaSentence(std::string("$GPHDT,27\x01\xff,T*03", 18), &sentence),
            NmeaFrameStatus::kNonPrintable);
  EXPECT_EQ(FrameNmeaSentence("GPHDT,274.07,T*03", &sentence), NmeaFrameStatus::kMalformed);
  EXPECT_EQ(FrameNmeaSentence("", &sentence), NmeaFrameStatus::kMalformed);
  EXPECT_EQ(FrameNmeaSentence(WithNmeaChecksum("gp,1"), &sentence), NmeaFrameStatus::kMalformed);
}

TEST(NmeaSentenceTest, WithChecksumRoundTrips) {
  NmeaSentence sentence;
  const std::string text = WithNmeaChecksum("GPZDA,193913.00,07,09,2018,00,00");
  EXPECT_EQ(text, "$GPZDA,193913.00,07,09,2018,00,00*63");  // as in gpsd's hemi.log
  EXPECT_EQ(FrameNmeaSentence(text, &sentence), NmeaFrameStatus::kOk);
}

}  // namespace
}  // namespace boresight
