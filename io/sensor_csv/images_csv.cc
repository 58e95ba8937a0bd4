#include "io/sensor_csv/images_csv.h"

#include <array>
#include <map>
#include <stdexcept>
#include <string_view>

#include "io/csv_table.h"
#include "io/csv_write.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/sensor_csv/sensor_csv_table.h"

namespace boresight {
namespace {

constexpr std::array<std::string_view, 2> kColumns = {"image", "t_cam"};

bool HasFolder(std::string_view name) {
  return name.find_first_of("/\\") != std::string_view::npos;
}

}  // namespace

std::vector<ImageCameraTime> ReadImagesCsv(std::istream& in, const std::string& source_name,
                                           std::vector<std::string>* warnings) {
  ReadReport report;
  const CsvTable table =
      sensor_csv_internal::ParseSensorCsv(in, source_name, "image,t_cam", kColumns, &report);
  const int image_column = table.RequireColumn("image");
  const int time_column = table.RequireColumn("t_cam");
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), report.warnings.begin(), report.warnings.end());
  }
  std::vector<ImageCameraTime> images;
  std::map<std::string, int> line_by_image;
  for (int row = 0; row < table.num_rows(); ++row) {
    ImageCameraTime image;
    image.source_line = table.row_line(row);
    image.image = table.NonEmptyText(row, image_column);
    if (HasFolder(image.image)) {
      throw table.ErrorAt(row, image_column,
                          "'" + image.image + "' has a folder; give the file name only");
    }
    const auto [it, inserted] = line_by_image.emplace(image.image, image.source_line);
    if (!inserted) {
      throw table.ErrorAt(row, image_column,
                          "duplicate image '" + image.image + "' (first on line " +
                              std::to_string(it->second) + ")");
    }
    std::string reason;
    if (!ParseIsoCameraTime(table.NonEmptyText(row, time_column), &image.t_cam, &reason)) {
      throw table.ErrorAt(row, time_column, reason);
    }
    images.push_back(std::move(image));
  }
  return images;
}

std::vector<ImageCameraTime> ReadImagesCsv(const std::filesystem::path& path,
                                           std::vector<std::string>* warnings) {
  std::ifstream in = OpenInputFile(path);
  return ReadImagesCsv(in, path.string(), warnings);
}

void WriteImagesCsv(std::ostream& out, std::span<const ImageCameraTime> images) {
  out << "# images.csv: capture time of each image in the camera clock (local, no zone)\n";
  std::vector<std::string> fields(kColumns.begin(), kColumns.end());
  WriteCsvRecord(out, fields);
  for (const ImageCameraTime& image : images) {
    if (image.image.empty()) throw std::invalid_argument("empty image name");
    if (HasFolder(image.image)) {
      throw std::invalid_argument("image name '" + image.image + "' has a folder");
    }
    fields[0] = image.image;
    fields[1] = FormatIsoCameraTime(image.t_cam, 6);
    WriteCsvRecord(out, fields);
  }
  sensor_csv_internal::CheckWritten(out, "images.csv");
}

std::optional<ImageCameraTime> ImageCameraTimeFromExif(const PhotoExif& exif) {
  if (!exif.t_cam) return std::nullopt;
  ImageCameraTime image;
  image.image = exif.file_name;
  image.t_cam = *exif.t_cam;
  return image;
}

}  // namespace boresight
