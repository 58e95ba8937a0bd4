#include "io/csv_table.h"

#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "expect_input_error.h"
#include "io/csv_write.h"
#include "io/input_error.h"

namespace boresight {
namespace {

CsvTable ParseText(const std::string& text, const std::string& source = "table.csv") {
  std::istringstream in(text);
  return CsvTable::Parse(in, source);
}

TEST(InputError, FormatsSourceLineKeyAndReason) {
  const InputError error("observations.csv", 17, "column u_px", "'abc' is not a number");
  EXPECT_STREQ(error.what(), "observations.csv:17: column u_px: 'abc' is not a number");
  EXPECT_EQ(error.source(), "observations.csv");
  EXPECT_EQ(error.line(), 17);
  EXPECT_EQ(error.key(), "column u_px");
  EXPECT_EQ(error.reason(), "'abc' is not a number");
  EXPECT_STREQ(InputError("camera.yaml", 0, "fx_px", "missing required key").what(),
               "camera.yaml: fx_px: missing required key");
  EXPECT_STREQ(InputError("a.csv", 3, "", "bad").what(), "a.csv:3: bad");
}

TEST(InputErrorList, ListsEveryProblemAndIsAnInputError) {
  const InputErrorList list("obs.csv", {InputError("obs.csv", 2, "column point_id", "unknown"),
                                        InputError("obs.csv", 5, "column u_px", "outside")});
  ASSERT_EQ(list.errors().size(), 2u);
  EXPECT_EQ(list.errors()[1].line(), 5);
  EXPECT_STREQ(list.what(),
               "obs.csv: 2 problems:\n  obs.csv:2: column point_id: unknown\n  obs.csv:5: column "
               "u_px: outside");
  const InputError& as_base = list;
  EXPECT_EQ(as_base.line(), 0);
  EXPECT_EQ(as_base.source(), "obs.csv");
}

TEST(CsvTable, ReadsHeaderRowsAndLineNumbersSkippingBlankAndCommentLines) {
  const CsvTable table = ParseText(
      "# a comment\n"
      "\n"
      "id, x_m ,y_m\n"
      "  # an indented comment\n"
      "P1,1.5,2\n"
      "   \n"
      "P2 , -3 , 4e2\n");
  ASSERT_TRUE(table.has_header());
  EXPECT_EQ(table.header_line(), 3);
  EXPECT_EQ(table.column_names(), (std::vector<std::string>{"id", "x_m", "y_m"}));
  ASSERT_EQ(table.num_rows(), 2);
  EXPECT_EQ(table.row_line(0), 5);
  EXPECT_EQ(table.row_line(1), 7);
  EXPECT_EQ(table.Text(1, 0), "P2");
  EXPECT_EQ(table.Number(0, 1), 1.5);
  EXPECT_EQ(table.Number(1, 1), -3.0);
  EXPECT_EQ(table.Number(1, 2), 400.0);
  EXPECT_EQ(table.FindColumn("y_m"), 2);
  EXPECT_EQ(table.FindColumn("z_m"), std::nullopt);
}

TEST(CsvTable, QuotedFieldsKeepCommasQuotesSpacesAndLineBreaks) {
  const CsvTable table = ParseText(
      "id,note\n"
      "\"wall, north\",\"say \"\"hi\"\"\"\n"
      "  \" padded \"  ,\"two\n"
      "lines\"\n"
      "\"#not a comment\",a#b\n"
      "\"\",\n");
  ASSERT_EQ(table.num_rows(), 4);
  EXPECT_EQ(table.Text(0, 0), "wall, north");
  EXPECT_EQ(table.Text(0, 1), "say \"hi\"");
  EXPECT_EQ(table.Text(1, 0), " padded ");
  EXPECT_EQ(table.Text(1, 1), "two\nlines");
  EXPECT_EQ(table.row_line(1), 3);
  EXPECT_EQ(table.Text(2, 0), "#not a comment");
  EXPECT_EQ(table.Text(2, 1), "a#b");
  EXPECT_EQ(table.row_line(2), 5);
  EXPECT_EQ(table.Text(3, 0), "");
  EXPECT_EQ(table.Text(3, 1), "");
}

TEST(CsvTable, AcceptsCrLfAndCrLineEndsAndAByteOrderMark) {
  const CsvTable crlf = ParseText("\xEF\xBB\xBFid,v\r\n\r\na,1\r\nb,2\r\n");
  EXPECT_EQ(crlf.column_names().front(), "id");
  ASSERT_EQ(crlf.num_rows(), 2);
  EXPECT_EQ(crlf.row_line(1), 4);
  EXPECT_EQ(crlf.Text(1, 1), "2");
  const CsvTable cr = ParseText("id,v\ra,1\rb,2");
  ASSERT_EQ(cr.num_rows(), 2);
  EXPECT_EQ(cr.row_line(1), 3);
  EXPECT_EQ(cr.Text(1, 1), "2");
}

TEST(CsvTable, EmptyOrCommentOnlyInputHasNoHeader) {
  EXPECT_FALSE(ParseText("").has_header());
  EXPECT_FALSE(ParseText("# only\n\n  \n# comments\n").has_header());
  const CsvTable header_only = ParseText("a,b\n");
  EXPECT_TRUE(header_only.has_header());
  EXPECT_EQ(header_only.num_rows(), 0);
}

TEST(CsvTable, SyntaxErrorsNameLineAndColumn) {
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,v\na,1\nb,\"open\n\nmore\n"); }, "table.csv", 3,
                               "column v", "unterminated quoted field"));
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,v\n\"a\"x,1\n"); }, "table.csv", 2, "column id",
                               "unexpected character 'x' after the closing quote"));
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,v\na,1\nb,2\"\n"); }, "table.csv", 3, "column v",
                               "a '\"' inside a field"));
}

TEST(CsvTable, HeaderErrorsNameTheColumn) {
  EXPECT_TRUE(ThrowsInputError([] { ParseText("# c\nid,,v\n"); }, "table.csv", 2, "column 2",
                               "empty column name"));
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,v,w,v\n"); }, "table.csv", 1, "column v",
                               "duplicate column name (columns 2 and 4)"));
}

TEST(CsvTable, RowsMustHaveAsManyFieldsAsTheHeader) {
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,u,v\na,1,2\nb,1\n"); }, "table.csv", 3,
                               "column v", "missing: the row has 2 fields, the header 3"));
  EXPECT_TRUE(ThrowsInputError([] { ParseText("id,u\na,1,2\n"); }, "table.csv", 2, "column 3",
                               "the row has 3 fields, the header 2"));
}

TEST(CsvTable, TypedAccessNamesFileLineColumnAndReason) {
  std::string text = "image,point_id,u_px,v_px\n";
  for (int line = 2; line < 17; ++line) text += "a.jpg,P" + std::to_string(line) + ",1,2\n";
  text += "a.jpg,P17,abc,2\n";
  const CsvTable table = ParseText(text, "observations.csv");
  ASSERT_EQ(table.row_line(15), 17);
  try {
    (void)table.Number(15, 2);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "observations.csv:17: column u_px: 'abc' is not a number");
  }
}

TEST(CsvTable, NumberRejectsEmptyNonFiniteAndNonPositive) {
  const CsvTable table = ParseText("id,a,b\nx,,nan\ny,inf,0\nz,-1,1e999\n", "t.csv");
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.Number(0, 1); }, "t.csv", 2, "column a",
                               "empty, a number is required"));
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.Number(0, 2); }, "t.csv", 2, "column b",
                               "'nan' is not a finite number"));
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.Number(1, 1); }, "t.csv", 3, "column a",
                               "'inf' is not a finite number"));
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.PositiveNumber(1, 2); }, "t.csv", 3, "column b",
                               "must be positive, got 0"));
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.PositiveNumber(2, 1); }, "t.csv", 4, "column a",
                               "must be positive, got -1"));
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.Number(2, 2); }, "t.csv", 4, "column b",
                               "out of the range"));
  EXPECT_TRUE(
      ThrowsInputError([&] { (void)table.NonEmptyText(0, 1); }, "t.csv", 2, "column a", "empty"));
  EXPECT_EQ(ParseText("v\n2.5\n").PositiveNumber(0, 0), 2.5);
}

TEST(CsvTable, RequireColumnReportsTheHeaderLine) {
  const CsvTable table = ParseText("\n# c\nid,y_m,z_m\n1,2,3\n", "cp.csv");
  EXPECT_EQ(table.RequireColumn("z_m"), 2);
  EXPECT_TRUE(ThrowsInputError([&] { (void)table.RequireColumn("x_m"); }, "cp.csv", 3, "column x_m",
                               "missing required column (the header has: id, y_m, z_m)"));
}

TEST(CsvTable, UnknownColumnsInHeaderOrder) {
  const CsvTable table = ParseText("colour,id,x_m,note\n");
  constexpr std::array<std::string_view, 2> kKnown = {"id", "x_m"};
  EXPECT_EQ(table.UnknownColumns(kKnown), (std::vector<std::string>{"colour", "note"}));
}

TEST(CsvWrite, QuotesOnlyWhereNeeded) {
  EXPECT_EQ(CsvField("P1"), "P1");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField(" x"), "\" x\"");
  EXPECT_EQ(CsvField("x\t"), "\"x\t\"");
  EXPECT_EQ(CsvField("#3"), "\"#3\"");
  EXPECT_EQ(CsvField("a#3"), "a#3");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
}

TEST(CsvWrite, RecordsReadBackUnchanged) {
  const std::vector<std::vector<std::string>> records = {
      {"id", "text"},       {"a,b", "say \"hi\""}, {" padded ", "#hash"},
      {"", "two\r\nlines"}, {"\"", ","},
  };
  std::ostringstream out;
  for (const std::vector<std::string>& record : records) WriteCsvRecord(out, record);
  const CsvTable table = ParseText(out.str());
  EXPECT_EQ(table.column_names(), records[0]);
  ASSERT_EQ(table.num_rows(), 4);
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 2; ++column) {
      EXPECT_EQ(table.Text(row, column), records[row + 1][column]) << row << " " << column;
    }
  }
  EXPECT_EQ(table.row_line(3), 6);  // the CRLF inside the quotes counts as a line
}

TEST(CsvWrite, SingleEmptyFieldIsNotABlankLine) {
  std::ostringstream out;
  WriteCsvRecord(out, std::vector<std::string>{"name"});
  WriteCsvRecord(out, std::vector<std::string>{""});
  const CsvTable table = ParseText(out.str());
  ASSERT_EQ(table.num_rows(), 1);
  EXPECT_EQ(table.Text(0, 0), "");
}

}  // namespace
}  // namespace boresight
