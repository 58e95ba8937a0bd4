#include "io/ulog/ulog_format.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "ulog_test_writer.h"

namespace boresight::ulog {
namespace {

TEST(UlogFormat, ParsesBasicArrayAndPaddingFields) {
  const Format format =
      ParseFormat("vehicle_attitude:uint64_t timestamp;float[4] q;uint8_t[4] _padding0;");
  EXPECT_EQ(format.name, "vehicle_attitude");
  ASSERT_EQ(format.fields.size(), 3u);
  EXPECT_EQ(format.fields[0].type, BasicType::kUint64);
  EXPECT_FALSE(format.fields[0].is_array);
  EXPECT_EQ(format.fields[1].type, BasicType::kFloat);
  EXPECT_TRUE(format.fields[1].is_array);
  EXPECT_EQ(format.fields[1].array_length, 4);
  EXPECT_EQ(format.fields[1].name, "q");
  EXPECT_TRUE(format.fields[2].is_padding);
  EXPECT_FALSE(format.fields[1].is_padding);
}

TEST(UlogFormat, RejectsBrokenText) {
  EXPECT_THROW(ParseFormat("no_colon uint8_t x;"), FormatError);
  EXPECT_THROW(ParseFormat("float:uint8_t x;"), FormatError);         // a basic type as name
  EXPECT_THROW(ParseFormat("m:uint8_t;"), FormatError);               // field without name
  EXPECT_THROW(ParseFormat("m:uint8_t[0] x;"), FormatError);          // empty array
  EXPECT_THROW(ParseFormat("m:uint8_t[x] x;"), FormatError);          // array length not a number
  EXPECT_THROW(ParseFormat("m:uint8_t x;uint16_t x;"), FormatError);  // duplicate field
  EXPECT_THROW(ParseFormat("m:"), FormatError);                       // no fields
  EXPECT_THROW(ParseFormat("m:uint8_t bad-name;"), FormatError);
}

TEST(UlogFormat, LaysOutNestedFormatsDefinedInAnyOrder) {
  FormatSet formats;
  // The outer format comes first and uses `inner` before it is defined.
  ASSERT_TRUE(formats.Add(ParseFormat("outer:uint64_t timestamp;inner[2] parts;int16_t tail;")));
  ASSERT_TRUE(formats.Add(ParseFormat("inner:uint8_t a;float b;uint8_t[3] _padding0;")));
  EXPECT_EQ(formats.SizeBytes("inner"), 8);
  EXPECT_EQ(formats.SizeBytes("outer"), 8 + 2 * 8 + 2);
  EXPECT_EQ(formats.TrailingPaddingBytes("inner"), 3);
  EXPECT_EQ(formats.TrailingPaddingBytes("outer"), 0);

  const auto b1 = formats.Locate("outer", "parts[1].b");
  ASSERT_TRUE(b1);
  EXPECT_EQ(b1->offset_bytes, 8 + 8 + 1);
  EXPECT_EQ(b1->type, BasicType::kFloat);
  const auto tail = formats.Locate("outer", "tail");
  ASSERT_TRUE(tail);
  EXPECT_EQ(tail->offset_bytes, 24);
  EXPECT_FALSE(formats.Locate("outer", "parts"));       // nested, not a value
  EXPECT_FALSE(formats.Locate("outer", "parts.b"));     // array of formats needs an index
  EXPECT_FALSE(formats.Locate("outer", "parts[2].b"));  // out of range
  EXPECT_FALSE(formats.Locate("outer", "missing"));

  // Reading a value through the located field, from an unaligned record.
  testing::Bytes record;
  record.U64(5).U8(1).F32(1.5f).Zeros(3).U8(2).F32(-2.25f).Zeros(3).Put<std::int16_t>(-7);
  EXPECT_EQ(ReadNumber(record.data(), *b1), -2.25);
  EXPECT_EQ(ReadNumber(record.data(), *tail), -7.0);
  EXPECT_EQ(ReadUint64(record.data(), *formats.Locate("outer", "timestamp")), 5u);
  // A record too short for the field gives no value.
  const std::vector<std::uint8_t> shorter(record.data().begin(), record.data().begin() + 20);
  EXPECT_FALSE(ReadNumber(shorter, *tail));
}

TEST(UlogFormat, ArrayElementsByIndex) {
  FormatSet formats;
  ASSERT_TRUE(formats.Add(ParseFormat("m:uint64_t timestamp;double[3] v;")));
  const auto v = formats.Locate("m", "v");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->array_length, 3);
  const auto v2 = formats.Locate("m", "v[2]");
  ASSERT_TRUE(v2);
  EXPECT_EQ(v2->offset_bytes, 24);
  EXPECT_EQ(v2->array_length, 1);
  testing::Bytes record;
  record.U64(1).F64(0.5).F64(1.5).F64(2.5);
  EXPECT_EQ(ReadNumber(record.data(), *v, 1), 1.5);
  EXPECT_EQ(ReadNumber(record.data(), *v2), 2.5);
  EXPECT_FALSE(ReadNumber(record.data(), *v, 3));
}

TEST(UlogFormat, UnknownNestedTypeAndCyclesAreErrors) {
  FormatSet formats;
  ASSERT_TRUE(formats.Add(ParseFormat("a:uint64_t timestamp;b x;")));
  EXPECT_THROW(formats.SizeBytes("a"), FormatError);  // b is not defined
  ASSERT_TRUE(formats.Add(ParseFormat("b:a[2] y;")));
  EXPECT_THROW(formats.SizeBytes("a"), FormatError);  // a -> b -> a
  EXPECT_THROW(formats.SizeBytes("nope"), FormatError);
  EXPECT_FALSE(formats.Add(ParseFormat("b:uint8_t z;")));  // duplicate name, first kept
}

}  // namespace
}  // namespace boresight::ulog
