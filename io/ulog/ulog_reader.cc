#include "io/ulog/ulog_reader.h"

#include <array>
#include <stdexcept>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/ulog/ulog_parser.h"
#include "io/ulog/ulog_sensor_topics.h"
#include "io/ulog/ulog_warnings.h"

namespace boresight {

UlogLog ReadUlog(std::span<const std::uint8_t> bytes, const std::string& source,
                 const UlogReadOptions& options) {
  if (options.max_warnings_per_kind < 0) {
    throw std::invalid_argument("UlogReadOptions::max_warnings_per_kind must be >= 0");
  }
  UlogLog log;
  ReadReport& report = log.sensors.report;
  ulog::WarningSink warnings(&report, options.max_warnings_per_kind);
  ulog::SensorTopicMapper mapper(&log.contents.formats, source, &report, &warnings);
  ulog::ParseUlog(
      bytes, source,
      [&](const ulog::Subscription& subscription, std::span<const std::uint8_t> record,
          std::int64_t offset) { mapper.OnData(subscription, record, offset); },
      &log.contents, &report, &warnings);
  mapper.Finish(options.gnss_topics, &log.sensors, &log.imu_accel_time_offset_s, &log.gnss_topic,
                &log.mag_topic);
  log.sensors.parameters = log.contents.initial_parameters;
  for (const ulog::ParameterChange& change : log.contents.parameter_changes) {
    log.sensors.parameters[change.name] = change.value;
  }
  warnings.Finish();
  return log;
}

UlogLog ReadUlog(std::istream& in, const std::string& source, const UlogReadOptions& options) {
  std::vector<char> text;
  // Reserve the rest of a seekable stream at once.
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const std::istream::pos_type end = in.tellg();
    if (end != std::istream::pos_type(-1) && end > start) {
      text.reserve(static_cast<std::size_t>(end - start));
    }
    in.seekg(start);
  }
  in.clear(in.rdstate() & ~std::ios::failbit);
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    text.insert(text.end(), chunk.data(), chunk.data() + in.gcount());
  }
  if (in.bad()) throw InputError(source, 0, "", "read error");
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()),
                                            text.size());
  return ReadUlog(bytes, source, options);
}

UlogLog ReadUlogFile(const std::filesystem::path& path, const UlogReadOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadUlog(in, path.string(), options);
}

}  // namespace boresight
