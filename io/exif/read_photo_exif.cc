#include "io/exif/read_photo_exif.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <exiv2/exiv2.hpp>

#include "io/exif/exif_gps.h"
#include "io/exif/exif_tags.h"
#include "io/input_error.h"
#include "io/input_file.h"

namespace boresight {
namespace {

using exif_internal::ExifTags;

// Exiv2 reports problems through one process-global log handler. While a file is read, the
// handler appends to the messages of the thread that reads it.
std::mutex exiv2_mutex;
thread_local std::vector<std::string>* exiv2_messages = nullptr;

void CollectExiv2Message(int level, const char* message) {
  if (exiv2_messages == nullptr || message == nullptr) return;
  std::string text = message;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const char* kind = level >= Exiv2::LogMsg::error ? "error" : "warning";
  exiv2_messages->push_back(std::string("Exiv2 ") + kind + ": " + text);
}

// The first usable text among `keys`; "" when none.
std::string FirstText(const ExifTags& tags, std::span<const std::string_view> keys) {
  for (std::string_view key : keys) {
    const Exiv2::Exifdatum* datum = tags.Find(key);
    if (datum == nullptr) continue;
    std::string text;
    if (datum->typeId() == Exiv2::asciiString) {
      text = tags.Text(key).value_or("");
    } else if (datum->typeId() == Exiv2::unsignedLong || datum->typeId() == Exiv2::unsignedShort) {
      text = datum->count() == 1 ? datum->toString() : "";
      if (text.empty()) tags.Warn(key, "is not a single number; ignored");
    } else {
      tags.Warn(key, "is not text; ignored");
    }
    if (!text.empty()) return text;
  }
  return "";
}

std::string RequiredText(const ExifTags& tags, std::string_view key) {
  std::optional<std::string> text = tags.Text(key);
  if (!text) {
    if (tags.Find(key) == nullptr) tags.Warn(key, "missing");
    return "";
  }
  if (text->empty()) tags.Warn(key, "empty");
  return *text;
}

void ReadIdentity(const ExifTags& tags, PhotoExif* exif) {
  exif->make = RequiredText(tags, "Exif.Image.Make");
  exif->model = RequiredText(tags, "Exif.Image.Model");
  constexpr std::array<std::string_view, 8> kSerialKeys = {
      "Exif.Photo.BodySerialNumber", "Exif.Image.CameraSerialNumber", "Exif.Nikon3.SerialNumber",
      "Exif.Nikon3.SerialNO",        "Exif.Canon.SerialNumber",       "Exif.Fujifilm.SerialNumber",
      "Exif.OlympusEq.SerialNumber", "Exif.Pentax.SerialNumber"};
  exif->serial_number = FirstText(tags, kSerialKeys);
  constexpr std::array<std::string_view, 2> kLensKeys = {"Exif.Photo.LensModel",
                                                         "Exif.Canon.LensModel"};
  exif->lens = FirstText(tags, kLensKeys);
  if (exif->lens.empty()) {
    if (const Exiv2::Exifdatum* nikon_lens = tags.Find("Exif.Nikon3.Lens")) {
      exif->lens = nikon_lens->print();
    }
  }
  const char* focal_key = "Exif.Photo.FocalLength";
  if (tags.Find(focal_key) == nullptr) {
    tags.Warn(focal_key, "missing");
  } else if (const std::optional<std::vector<double>> focal = tags.Rationals(focal_key, 1)) {
    if ((*focal)[0] > 0.0) {
      exif->focal_length_mm = (*focal)[0];
    } else {
      tags.Warn(focal_key, "is 0 (unknown to the camera); focal length left unknown");
    }
  }
}

void ReadCaptureTime(const ExifTags& tags, PhotoExif* exif) {
  const char* key = "Exif.Photo.DateTimeOriginal";
  if (tags.Find(key) == nullptr && tags.Find("Exif.Image.DateTimeOriginal") != nullptr) {
    key = "Exif.Image.DateTimeOriginal";  // TIFF/EP raw files keep it in IFD0
  }
  exif->date_time_original_text = tags.Text(key);
  if (!exif->date_time_original_text) {
    if (tags.Find(key) == nullptr) tags.Warn(key, "missing: the capture time is unknown");
    return;
  }
  std::string reason;
  CivilDateTime local;
  if (!ParseExifDateTime(*exif->date_time_original_text, &local, &reason)) {
    tags.Warn(key, reason + ": the capture time is unknown");
    return;
  }
  exif->date_time_original = local;
  CameraTime t_cam;
  t_cam.local = local;

  const char* sub_key = "Exif.Photo.SubSecTimeOriginal";
  exif->sub_sec_time_original = tags.Text(sub_key);
  if (exif->sub_sec_time_original) {
    if (!ParseExifSubSeconds(*exif->sub_sec_time_original, &t_cam.fraction_ns, &reason)) {
      tags.Warn(sub_key, reason + "; the capture time is taken to the whole second");
      t_cam.fraction_ns = 0;
    }
  }
  try {
    exif->t_cam_ns = t_cam.t_cam_ns();
    exif->t_cam = t_cam;
    exif->t_cam_s = t_cam.t_cam_s();
  } catch (const std::invalid_argument& error) {
    tags.Warn(key, "'" + *exif->date_time_original_text + "' is outside the years of t_cam_ns (" +
                       error.what() + "): the capture time is unknown");
  }

  const char* offset_key = "Exif.Photo.OffsetTimeOriginal";
  exif->offset_time_original = tags.Text(offset_key);
  if (exif->offset_time_original) {
    int offset_s = 0;
    if (ParseExifUtcOffset(*exif->offset_time_original, &offset_s, &reason)) {
      exif->utc_offset_s = offset_s;
      if (exif->t_cam_s) exif->t_utc_from_offset_s = *exif->t_cam_s - offset_s;
    } else {
      tags.Warn(offset_key, reason + "; the camera's zone is unknown");
    }
  }
}

// Warns when the camera clock and the GPS time are further apart than any time zone explains.
void CheckClockAgainstGps(const ExifTags& tags, const PhotoExif& exif) {
  if (!exif.t_cam_s || !exif.gps.t_utc_s) return;
  const double difference_h = (*exif.t_cam_s - *exif.gps.t_utc_s) / 3600.0;
  if (difference_h < -12.5 || difference_h > 14.5) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f", difference_h);
    tags.Warn("Exif.GPSInfo.GPSDateStamp",
              std::string("the camera clock minus GPS time is ") + text +
                  " h, more than any time zone: the GPS date or the camera clock is wrong");
  }
}

std::string FileNamePart(const std::string& source_name) {
  return std::filesystem::path(source_name).filename().string();
}

PhotoExif ReadOpened(Exiv2::Image& image, const std::string& source_name,
                     std::vector<std::string>* exiv2_log) {
  PhotoExif exif;
  exif.file_name = FileNamePart(source_name);
  image.readMetadata();
  for (const std::string& message : *exiv2_log) {
    exif.warnings.push_back(InputError::Format(source_name, 0, "", message));
  }
  exiv2_log->clear();
  const Exiv2::ExifData& data = image.exifData();
  if (data.empty()) {
    exif.warnings.push_back(
        InputError::Format(source_name, 0, "", "no EXIF data: camera and capture time unknown"));
    return exif;
  }
  const ExifTags tags(data, source_name, &exif.warnings);
  ReadIdentity(tags, &exif);
  ReadCaptureTime(tags, &exif);
  exif.gps = exif_internal::DecodeExifGps(tags);
  CheckClockAgainstGps(tags, exif);
  for (const std::string& message : *exiv2_log) {
    exif.warnings.push_back(InputError::Format(source_name, 0, "", message));
  }
  return exif;
}

// Opens with `open` and reads, turning every Exiv2 failure into an InputError.
template <typename Open>
PhotoExif ReadWithExiv2(const std::string& source_name, Open open) {
  const std::lock_guard<std::mutex> lock(exiv2_mutex);
  std::vector<std::string> log;
  const Exiv2::LogMsg::Handler previous_handler = Exiv2::LogMsg::handler();
  Exiv2::LogMsg::setHandler(CollectExiv2Message);
  exiv2_messages = &log;
  struct Restore {
    Exiv2::LogMsg::Handler handler;
    ~Restore() {
      exiv2_messages = nullptr;
      Exiv2::LogMsg::setHandler(handler);
    }
  } restore{previous_handler};
  try {
    auto image = open();
    if (image.get() == nullptr) {
      throw InputError(source_name, 0, "", "not an image file Exiv2 can read");
    }
    return ReadOpened(*image, source_name, &log);
  } catch (const Exiv2::AnyError& error) {
    std::string reason = std::string("not an image whose metadata Exiv2 can read: ") + error.what();
    for (const std::string& message : log) reason += "; " + message;
    throw InputError(source_name, 0, "", reason);
  }
}

}  // namespace

PhotoExif ReadPhotoExif(const std::filesystem::path& path) {
  const std::string name = path.string();
  { std::ifstream probe = OpenInputFile(path); }  // throws a clear error for a missing file
  return ReadWithExiv2(name, [&] { return Exiv2::ImageFactory::open(name); });
}

PhotoExif ReadPhotoExif(std::span<const std::uint8_t> bytes, const std::string& source_name) {
  if (bytes.empty()) throw InputError(source_name, 0, "", "empty: no image data");
  return ReadWithExiv2(source_name, [&] {
    return Exiv2::ImageFactory::open(bytes.data(), static_cast<long>(bytes.size()));
  });
}

}  // namespace boresight
