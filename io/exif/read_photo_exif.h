// Reading a photo's EXIF (camera identity, capture time in the camera clock, GPS fix) with Exiv2
// into PhotoExif (photo_exif.h). JPEG, TIFF and the TIFF-based raw formats (NEF, ...) are read.
//
// Tags used: Exif.Image.Make/Model; serial from Exif.Photo.BodySerialNumber, else
// Exif.Image.CameraSerialNumber, else the maker note's (Nikon SerialNumber/SerialNO, Canon,
// Fujifilm, Olympus, Pentax); lens from Exif.Photo.LensModel, else Canon LensModel, else Exiv2's
// rendering of Nikon's Lens tag ("50mm F1.8"); Exif.Photo.FocalLength (mm; 0 means unknown);
// Exif.Photo.DateTimeOriginal (or the IFD0 copy raw files carry), SubSecTimeOriginal and
// OffsetTimeOriginal; the GPS IFD (exif_gps.h). DateTime and DateTimeDigitized are not used: they
// may be edit or scan times.
//
// Bad input: a file that cannot be opened or that Exiv2 cannot parse as an image throws
// InputError (source = the name given, line 0). Inside a readable image, every missing essential
// tag (Make, Model, FocalLength, DateTimeOriginal), every unusable tag and every message Exiv2 logs
// while reading (a corrupt IFD, a bad maker note) becomes a warning naming the file and the tag;
// the value is then left empty. Nothing throws for a bad tag.
// Thread safety: reads are serialised internally (Exiv2's log handler is process-global).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "io/exif/photo_exif.h"

namespace boresight {

// Reads the image file at `path`. file_name is the path's last component; warnings and errors name
// the path as given.
PhotoExif ReadPhotoExif(const std::filesystem::path& path);

// Reads an image held in memory. `source_name` (usually the file name or path) names it in
// warnings and errors, and its last path component becomes file_name.
PhotoExif ReadPhotoExif(std::span<const std::uint8_t> bytes, const std::string& source_name);

}  // namespace boresight
