#include "io/nmea/nmea_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/nmea/nmea_attitude_sentences.h"
#include "io/nmea/nmea_epochs.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_position_sentences.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool HasNonPrintable(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte > 0x7E;
  });
}

// `flash` or `*flash*` (any case): a Solmeta photo event.
bool IsFlashLine(std::string_view text) {
  if (text.size() >= 2 && text.front() == '*' && text.back() == '*') {
    text = text.substr(1, text.size() - 2);
  }
  if (text.size() != 5) return false;
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "flash";
}

std::string Hex(std::uint8_t value) {
  char text[3];
  std::snprintf(text, sizeof(text), "%02X", value);
  return text;
}

class Reader {
 public:
  Reader(const std::string& source, const NmeaReadOptions& options) : options_(options) {
    result_.report.read.source = source;
  }

  NmeaReadResult Run(std::string_view bytes) {
    result_.report.read.bytes_read = static_cast<std::int64_t>(bytes.size());
    std::size_t start = 0;
    int line = 0;
    while (start < bytes.size()) {
      const std::size_t end = bytes.find('\n', start);
      const bool has_newline = end != std::string_view::npos;
      const std::size_t stop = has_newline ? end : bytes.size();
      ProcessLine(bytes.substr(start, stop - start), ++line, static_cast<std::int64_t>(start),
                  !has_newline);
      start = stop + 1;
    }
    result_.report.lines = line;
    Finish();
    return std::move(result_);
  }

 private:
  void ProcessLine(std::string_view text, int line, std::int64_t offset, bool last_unterminated) {
    while (!text.empty() && IsSpace(text.back())) text.remove_suffix(1);
    while (!text.empty() && IsSpace(text.front())) {
      text.remove_prefix(1);
      ++offset;
    }
    NmeaReport& report = result_.report;
    if (text.empty()) {
      ++report.empty_lines;
      return;
    }
    if (options_.hash_lines_are_comments && text.front() == '#') {
      ++report.comment_lines;
      return;
    }
    if (IsFlashLine(text)) {
      ++report.flash_lines;
      GeotaggerFlash flash;
      flash.line = line;
      result_.stream.flashes.push_back(flash);
      return;
    }
    const std::size_t first = text.find_first_of("$!");
    if (first == std::string_view::npos) {
      AddJunk(text, line, offset, "no sentence start '$' in the line");
      if (last_unterminated) MarkTruncatedTail(offset);
      return;
    }
    if (first > 0) AddJunk(text.substr(0, first), line, offset, "text before the sentence start");
    std::size_t begin = first;
    while (begin < text.size()) {
      std::size_t next = text.find_first_of("$!", begin + 1);
      if (next == std::string_view::npos) next = text.size();
      const bool last_segment = next == text.size();
      ProcessSentence(text.substr(begin, next - begin), line,
                      offset + static_cast<std::int64_t>(begin), last_segment,
                      last_segment && last_unterminated);
      begin = next;
    }
  }

  void AddJunk(std::string_view text, int line, std::int64_t offset, const std::string& detail) {
    if (HasNonPrintable(text)) {
      AddProblem(NmeaProblemKind::kGarbage, line, offset, text.size(), false,
                 std::to_string(text.size()) + " bytes of binary garbage skipped");
    } else {
      AddProblem(NmeaProblemKind::kCutSentence, line, offset, text.size(), false,
                 detail + ": '" + std::string(text.substr(0, 40)) + "' skipped");
    }
  }

  void ProcessSentence(std::string_view text, int line, std::int64_t offset, bool last_segment,
                       bool at_unterminated_end) {
    NmeaSentence sentence;
    const NmeaFrameStatus status = FrameNmeaSentence(text, &sentence);
    switch (status) {
      case NmeaFrameStatus::kOk:
        Dispatch(sentence, line, offset, text.size());
        return;
      case NmeaFrameStatus::kBadChecksum: {
        const bool keep = options_.accept_bad_checksums;
        AddProblem(NmeaProblemKind::kBadChecksum, line, offset, text.size(), keep,
                   std::string(sentence.address) + ": checksum " + Hex(sentence.checksum_given) +
                       " given, " + Hex(sentence.checksum_computed) + " computed" +
                       (keep ? " (accepted by option)" : "; sentence rejected"));
        if (keep) Dispatch(sentence, line, offset, text.size());
        return;
      }
      case NmeaFrameStatus::kNonPrintable:
        AddProblem(
            NmeaProblemKind::kGarbage, line, offset, text.size(), false,
            "sentence holds binary bytes; " + std::to_string(text.size()) + " bytes skipped");
        return;
      case NmeaFrameStatus::kNoChecksum:
      case NmeaFrameStatus::kMalformed:
        AddProblem(NmeaProblemKind::kCutSentence, line, offset, text.size(), false,
                   std::string(status == NmeaFrameStatus::kNoChecksum
                                   ? (last_segment ? "no *HH checksum at the end"
                                                   : "cut by the next sentence on the line")
                                   : "no valid address") +
                       ": '" + std::string(text.substr(0, 40)) + "' skipped");
        if (at_unterminated_end) MarkTruncatedTail(offset);
        return;
    }
  }

  void Dispatch(const NmeaSentence& sentence, int line, std::int64_t offset, std::size_t bytes) {
    NmeaReport& report = result_.report;
    ++report.read.messages_by_name[sentence.type];
    ++report.talkers[sentence.talker];
    ++valid_sentences_;
    GeotaggerStream& stream = result_.stream;
    const std::string& type = sentence.type;
    try {
      if (type == "GGA") {
        stream.fixes.push_back(DecodeGga(sentence, line));
      } else if (type == "RMC") {
        stream.fixes.push_back(DecodeRmc(sentence, line));
      } else if (type == "ZDA") {
        stream.zdas.push_back(DecodeZda(sentence, line));
      } else if (type == "GSA") {
        stream.dops.push_back(DecodeGsa(sentence, line));
      } else if (type == "PTNTHPR") {
        stream.attitudes.push_back(DecodePtnthpr(sentence, line));
      } else if (type == "PASHR" && IsAttitudePashr(sentence)) {
        stream.attitudes.push_back(DecodePashr(sentence, line));
      } else if (type == "HDT") {
        stream.attitudes.push_back(DecodeHdt(sentence, line));
      } else if (type == "HDM") {
        stream.attitudes.push_back(DecodeHdm(sentence, line));
      } else if (type == "HDG") {
        stream.attitudes.push_back(DecodeHdg(sentence, line));
      } else {
        const std::string name = type == "PASHR" ? "PASHR," + std::string(sentence.Field(1)) : type;
        ++report.not_decoded_by_type[name];
        return;
      }
      ++report.sentences_decoded;
    } catch (const NmeaFieldError& error) {
      AddProblem(NmeaProblemKind::kBadField, line, offset, bytes, false,
                 std::string(sentence.address) + " " + error.what() + "; sentence rejected");
    }
  }

  void AddProblem(NmeaProblemKind kind, int line, std::int64_t offset, std::size_t bytes, bool kept,
                  std::string detail) {
    NmeaProblem problem;
    problem.kind = kind;
    problem.line = line;
    problem.byte_offset = offset;
    problem.bytes = static_cast<std::int64_t>(bytes);
    problem.kept = kept;
    problem.detail = std::move(detail);
    result_.report.problems.push_back(std::move(problem));
  }

  void MarkTruncatedTail(std::int64_t offset) {
    result_.report.read.truncated_tail = true;
    result_.report.read.truncated_tail_offset = offset;
  }

  template <typename Record>
  void ReportNoEpoch(const std::vector<Record>& records, const char* what) {
    for (const Record& record : records) {
      if (record.time_source == TimeSource::kNone) {
        AddProblem(NmeaProblemKind::kNoEpoch, record.line, -1, 0, true,
                   std::string(what) + " has no time: the stream has no RMC, GGA or ZDA time");
      }
    }
  }

  void Finish() {
    NmeaReport& report = result_.report;
    ReadReport& read = report.read;
    if (valid_sentences_ == 0 && report.flash_lines == 0) {
      throw InputError(
          read.source, 0, "",
          "no valid NMEA sentence in " + std::to_string(report.lines) + " lines (" +
              std::to_string(report.Count(NmeaProblemKind::kBadChecksum)) + " bad checksums, " +
              std::to_string(report.Count(NmeaProblemKind::kGarbage)) + " garbage, " +
              std::to_string(report.Count(NmeaProblemKind::kCutSentence)) + " cut sentences)");
    }
    const EpochSummary epochs = ApplyEpochRules(
        {options_.prefer_following_epoch, options_.epoch_from_any_timed_sentence}, &result_.stream);
    report.epoch_sentence = epochs.epoch_sentence;
    ReportNoEpoch(result_.stream.attitudes, "attitude record");
    ReportNoEpoch(result_.stream.dops, "GSA record");
    ReportNoEpoch(result_.stream.flashes, "flash line");
    std::stable_sort(report.problems.begin(), report.problems.end(),
                     [](const NmeaProblem& a, const NmeaProblem& b) { return a.line < b.line; });

    read.records_read = report.sentences_decoded + report.flash_lines;
    for (const NmeaProblem& problem : report.problems) {
      if (problem.kind == NmeaProblemKind::kNoEpoch || problem.kept) continue;
      ++read.bad_records;
      read.bytes_skipped += problem.bytes;
    }
    int listed = 0;
    for (const NmeaProblem& problem : report.problems) {
      if (listed++ >= options_.max_warnings) break;
      std::string where = read.source + ":" + std::to_string(problem.line);
      if (problem.byte_offset >= 0) where += " (byte " + std::to_string(problem.byte_offset) + ")";
      read.warnings.push_back(where + ": " + NmeaProblemKindName(problem.kind) + ": " +
                              problem.detail);
    }
    if (listed > options_.max_warnings) {
      read.warnings.push_back(read.source + ": " +
                              std::to_string(report.problems.size() - options_.max_warnings) +
                              " more problems not listed here");
    }
    for (NmeaProblemKind kind :
         {NmeaProblemKind::kGarbage, NmeaProblemKind::kCutSentence, NmeaProblemKind::kBadChecksum,
          NmeaProblemKind::kBadField, NmeaProblemKind::kNoEpoch}) {
      const int count = report.Count(kind);
      if (count > 0) {
        read.warnings.push_back(read.source + ": " + std::to_string(count) + " lines with " +
                                NmeaProblemKindName(kind) + " in total");
      }
    }
    for (const auto& [type, count] : report.not_decoded_by_type) {
      read.warnings.push_back(read.source + ": " + std::to_string(count) + " " + type +
                              " sentences valid but not decoded (type not used)");
    }
    if (epochs.records_without_date > 0) {
      read.warnings.push_back(read.source + ": " + std::to_string(epochs.records_without_date) +
                              " records have a time of day but no date (no RMC or ZDA date)");
    }
  }

  NmeaReadOptions options_;
  NmeaReadResult result_;
  int valid_sentences_ = 0;
};

}  // namespace

NmeaReadResult ReadNmea(std::string_view bytes, const std::string& source,
                        const NmeaReadOptions& options) {
  return Reader(source, options).Run(bytes);
}

NmeaReadResult ReadNmea(std::istream& in, const std::string& source,
                        const NmeaReadOptions& options) {
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(source, 0, "", "the stream cannot be read");
  return ReadNmea(std::string_view(bytes), source, options);
}

NmeaReadResult ReadNmeaFile(const std::filesystem::path& path, const NmeaReadOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadNmea(in, path.string(), options);
}

}  // namespace boresight
