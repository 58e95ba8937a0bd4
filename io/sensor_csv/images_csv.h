// images.csv: the capture time of each image in the camera clock, for campaigns without the JPEGs
// at hand. The same representation as the EXIF reader's (io/exif/camera_time.h): a CameraTime whose
// t_cam_ns counts from 1970-01-01 00:00:00 of the camera clock, no zone applied.
//
// Columns: image,t_cam
//   image  the image file name, no folder, unique, non-empty
//   t_cam  YYYY-MM-DDTHH:MM:SS.ffffff, the camera's local clock reading (DateTimeOriginal +
//          SubSecTimeOriginal); the reader accepts 0 to 9 fraction digits, no zone suffix.
// Rows keep the file order (images need not be in time order). CSV syntax as in csv_table.h;
// unknown columns are ignored with a warning; a bad row throws InputError
// ("images.csv:4: column t_cam: '2016-09-28 18:18:05' is not YYYY-MM-DDTHH:MM:SS[...]").
// The writer writes six fraction digits (microseconds, rounded), so Read(Write(x)) == x for times
// given to the microsecond.
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "io/exif/camera_time.h"
#include "io/exif/photo_exif.h"

namespace boresight {

struct ImageCameraTime {
  std::string image;    // file name without folder
  CameraTime t_cam;     // capture time in the camera clock
  int source_line = 0;  // line in images.csv (0 when not read from a file)
};

std::vector<ImageCameraTime> ReadImagesCsv(std::istream& in, const std::string& source_name,
                                           std::vector<std::string>* warnings = nullptr);
std::vector<ImageCameraTime> ReadImagesCsv(const std::filesystem::path& path,
                                           std::vector<std::string>* warnings = nullptr);

// Writes a comment line, the header and one row per image. Throws std::invalid_argument for an
// empty image name or one with a folder, std::runtime_error when the stream fails.
void WriteImagesCsv(std::ostream& out, std::span<const ImageCameraTime> images);

// The images.csv row of a photo read from EXIF; nullopt when the photo has no capture time.
std::optional<ImageCameraTime> ImageCameraTimeFromExif(const PhotoExif& exif);

}  // namespace boresight
