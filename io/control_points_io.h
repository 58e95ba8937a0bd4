// Reading, checking and writing the campaign's control_points.csv and observations.csv.
//
// control_points.csv: columns id,x_m,y_m,z_m[,sigma_x_m,sigma_y_m,sigma_z_m]; coordinates of each
//   surveyed point in the campaign's `world` frame, metres; sigmas are 1-sigma per axis, metres.
// observations.csv: columns image,point_id,u_px,v_px[,sigma_px]; `image` is the image file name
//   without folder, (u_px, v_px) the measured pixel with the centre of the top-left pixel at (0, 0)
//   (u right, v down), sigma_px the 1-sigma per axis in pixels.
// CSV syntax as in csv_table.h (columns by name in any order, '#' comments, quoted fields). Columns
// other than these are ignored and reported as warnings. The sigma columns are optional; where the
// header has them, a row may leave them all empty (no sigma for that row: has_sigma = false and
// the sigma members are zero) or give all of them, each > 0. docs/formats.md shows examples.
//
// Errors: the readers throw an InputError at the first problem, naming the file, line and column
// (missing column, empty or non-numeric or non-finite value, sigma <= 0, duplicate control point
// id, the same point observed twice in one image, an image name with a folder, an empty file, a
// file with a header only). ValidateObservations, which checks the two files against each other,
// instead collects every problem and throws them together as one InputErrorList, so that the user
// can fix all of them in one go.
//
// The writers use the shortest text that reads back to the same double, so
// Read(Write(x)) == x exactly (apart from ImageObservation::source_line, which the reader sets).
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "calib/camera/camera.h"
#include "calib/estimate/control_point.h"

namespace boresight {

// Reads control_points.csv from `in`; `source_name` names it in messages. Unknown columns are
// appended to *warnings (when given) as "source:line: column name: unknown column, ignored".
std::vector<ControlPoint> ReadControlPointsCsv(std::istream& in, const std::string& source_name,
                                               std::vector<std::string>* warnings = nullptr);
// Same, from a file; the path as given names it in messages.
std::vector<ControlPoint> ReadControlPointsCsv(const std::filesystem::path& path,
                                               std::vector<std::string>* warnings = nullptr);

// Reads observations.csv from `in`; source_line of each observation is its line in the input.
std::vector<ImageObservation> ReadObservationsCsv(std::istream& in, const std::string& source_name,
                                                  std::vector<std::string>* warnings = nullptr);
// Same, from a file.
std::vector<ImageObservation> ReadObservationsCsv(const std::filesystem::path& path,
                                                  std::vector<std::string>* warnings = nullptr);

struct ObservationCheckOptions {
  // false: every point_id must be a control point. true: an id that is no control point is a tie
  // point, accepted when it is observed in at least two images (in one image it is an error).
  bool allow_tie_points = false;
};

// Checks observations (read from `source_name`) against the control points and, when given, the
// camera: point ids that are no control point (see options), and pixels outside the image
// ([-0.5, width_px - 0.5) x [-0.5, height_px - 0.5), CameraIntrinsics::ContainsPixel). Collects
// every problem, each naming source_name, the observation's source_line and the column, and throws
// them together as one InputErrorList; returns normally when there is none.
void ValidateObservations(const std::vector<ImageObservation>& observations,
                          const std::vector<ControlPoint>& control_points,
                          const std::optional<CameraIntrinsics>& camera,
                          const std::string& source_name,
                          const ObservationCheckOptions& options = {});

// Writes control_points.csv: a comment line, the header (with the sigma columns when any point has
// a sigma; empty fields for points without) and one row per point, in the given order.
// Throws std::invalid_argument for an empty id, a non-finite value or a sigma <= 0, and
// std::runtime_error when the stream fails. An empty list gives a file with a header only, which
// the reader rejects.
void WriteControlPointsCsv(std::ostream& out, const std::vector<ControlPoint>& control_points);

// Writes observations.csv likewise (sigma_px column when any observation has a sigma).
// Throws std::invalid_argument for an empty image name or point id, an image name with a folder,
// a non-finite value or a sigma <= 0, and std::runtime_error when the stream fails.
void WriteObservationsCsv(std::ostream& out, const std::vector<ImageObservation>& observations);

}  // namespace boresight
