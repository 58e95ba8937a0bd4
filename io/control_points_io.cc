#include "io/control_points_io.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "io/csv_table.h"
#include "io/csv_write.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/number_text.h"

namespace boresight {
namespace {

constexpr std::array<std::string_view, 7> kControlPointColumns = {
    "id", "x_m", "y_m", "z_m", "sigma_x_m", "sigma_y_m", "sigma_z_m"};
constexpr std::array<std::string_view, 5> kObservationColumns = {"image", "point_id", "u_px",
                                                                 "v_px", "sigma_px"};
constexpr std::string_view kControlPointHeader = "id,x_m,y_m,z_m[,sigma_x_m,sigma_y_m,sigma_z_m]";
constexpr std::string_view kObservationHeader = "image,point_id,u_px,v_px[,sigma_px]";

std::string Quoted(std::string_view text) {
  std::string quoted(1, '\'');
  quoted += text;
  quoted += '\'';
  return quoted;
}

// Appends a warning for every column of `table` that is not in `known`.
void WarnUnknownColumns(const CsvTable& table, std::span<const std::string_view> known,
                        std::vector<std::string>* warnings) {
  if (warnings == nullptr) return;
  for (const std::string& name : table.UnknownColumns(known)) {
    warnings->push_back(InputError::Format(table.source_name(), table.header_line(),
                                           "column " + name, "unknown column, ignored"));
  }
}

// Throws unless the table has a header and at least one row.
void RequireRows(const CsvTable& table, std::string_view header, std::string_view what) {
  if (!table.has_header()) {
    throw InputError(table.source_name(), 0, "",
                     "file is empty: expected the header " + std::string(header));
  }
  if (table.num_rows() == 0) {
    throw InputError(table.source_name(), table.header_line(), "",
                     "no " + std::string(what) + " (the file has a header only)");
  }
}

// Columns of the three control point sigmas, or nullopt when the header has none of them.
std::optional<std::array<int, 3>> SigmaColumns(const CsvTable& table) {
  constexpr std::array<std::string_view, 3> kNames = {"sigma_x_m", "sigma_y_m", "sigma_z_m"};
  std::array<std::optional<int>, 3> found;
  std::string present;
  for (int axis = 0; axis < 3; ++axis) {
    found[axis] = table.FindColumn(kNames[axis]);
    if (found[axis] && present.empty()) present = kNames[axis];
  }
  if (present.empty()) return std::nullopt;
  std::array<int, 3> columns{};
  for (int axis = 0; axis < 3; ++axis) {
    if (!found[axis]) {
      throw table.HeaderErrorAt(kNames[axis],
                                "missing: sigma_x_m, sigma_y_m and sigma_z_m come together, and "
                                "the header has " +
                                    present);
    }
    columns[axis] = *found[axis];
  }
  return columns;
}

void CheckFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not finite");
}

void CheckSigma(double sigma, const std::string& what) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument(what + " must be positive and finite, got " + FormatDouble(sigma));
  }
}

bool HasFolder(std::string_view image_name) {
  return image_name.find_first_of("/\\") != std::string_view::npos;
}

void CheckStream(const std::ostream& out, std::string_view what) {
  if (!out) throw std::runtime_error(std::string(what) + ": writing to the stream failed");
}

}  // namespace

std::vector<ControlPoint> ReadControlPointsCsv(std::istream& in, const std::string& source_name,
                                               std::vector<std::string>* warnings) {
  const CsvTable table = CsvTable::Parse(in, source_name);
  if (!table.has_header()) RequireRows(table, kControlPointHeader, "control points");
  const int id_column = table.RequireColumn("id");
  const std::array<int, 3> xyz_columns = {table.RequireColumn("x_m"), table.RequireColumn("y_m"),
                                          table.RequireColumn("z_m")};
  const std::optional<std::array<int, 3>> sigma_columns = SigmaColumns(table);
  WarnUnknownColumns(table, kControlPointColumns, warnings);
  RequireRows(table, kControlPointHeader, "control points");

  std::vector<ControlPoint> points;
  std::map<std::string, int> line_by_id;
  for (int row = 0; row < table.num_rows(); ++row) {
    ControlPoint point;
    point.id = table.NonEmptyText(row, id_column);
    const auto [it, inserted] = line_by_id.emplace(point.id, table.row_line(row));
    if (!inserted) {
      throw table.ErrorAt(row, id_column,
                          "duplicate id " + Quoted(point.id) + " (first on line " +
                              std::to_string(it->second) + ")");
    }
    for (int axis = 0; axis < 3; ++axis) {
      point.point_in_world_m[axis] = table.Number(row, xyz_columns[axis]);
    }
    if (sigma_columns) {
      int num_empty = 0;
      for (int column : *sigma_columns) num_empty += table.Text(row, column).empty() ? 1 : 0;
      if (num_empty > 0 && num_empty < 3) {
        for (int column : *sigma_columns) {
          if (table.Text(row, column).empty()) {
            throw table.ErrorAt(row, column,
                                "empty while the other sigma columns of this row are given: give "
                                "all three or none");
          }
        }
      }
      if (num_empty == 0) {
        for (int axis = 0; axis < 3; ++axis) {
          point.sigma_in_world_m[axis] = table.PositiveNumber(row, (*sigma_columns)[axis]);
        }
        point.has_sigma = true;
      }
    }
    points.push_back(std::move(point));
  }
  return points;
}

std::vector<ControlPoint> ReadControlPointsCsv(const std::filesystem::path& path,
                                               std::vector<std::string>* warnings) {
  std::ifstream in = OpenInputFile(path);
  return ReadControlPointsCsv(in, path.string(), warnings);
}

std::vector<ImageObservation> ReadObservationsCsv(std::istream& in, const std::string& source_name,
                                                  std::vector<std::string>* warnings) {
  const CsvTable table = CsvTable::Parse(in, source_name);
  if (!table.has_header()) RequireRows(table, kObservationHeader, "observations");
  const int image_column = table.RequireColumn("image");
  const int point_column = table.RequireColumn("point_id");
  const int u_column = table.RequireColumn("u_px");
  const int v_column = table.RequireColumn("v_px");
  const std::optional<int> sigma_column = table.FindColumn("sigma_px");
  WarnUnknownColumns(table, kObservationColumns, warnings);
  RequireRows(table, kObservationHeader, "observations");

  std::vector<ImageObservation> observations;
  std::map<std::pair<std::string, std::string>, int> line_by_image_and_point;
  for (int row = 0; row < table.num_rows(); ++row) {
    ImageObservation observation;
    observation.source_line = table.row_line(row);
    observation.image_name = table.NonEmptyText(row, image_column);
    if (HasFolder(observation.image_name)) {
      throw table.ErrorAt(
          row, image_column,
          Quoted(observation.image_name) + " contains a folder: give the image file name only");
    }
    observation.point_id = table.NonEmptyText(row, point_column);
    const auto [it, inserted] = line_by_image_and_point.emplace(
        std::make_pair(observation.image_name, observation.point_id), observation.source_line);
    if (!inserted) {
      throw table.ErrorAt(row, point_column,
                          "point " + Quoted(observation.point_id) + " is observed twice in image " +
                              Quoted(observation.image_name) + " (first on line " +
                              std::to_string(it->second) + ")");
    }
    observation.pixel_px.x() = table.Number(row, u_column);
    observation.pixel_px.y() = table.Number(row, v_column);
    if (sigma_column && !table.Text(row, *sigma_column).empty()) {
      observation.sigma_px = table.PositiveNumber(row, *sigma_column);
      observation.has_sigma = true;
    }
    observations.push_back(std::move(observation));
  }
  return observations;
}

std::vector<ImageObservation> ReadObservationsCsv(const std::filesystem::path& path,
                                                  std::vector<std::string>* warnings) {
  std::ifstream in = OpenInputFile(path);
  return ReadObservationsCsv(in, path.string(), warnings);
}

void ValidateObservations(const std::vector<ImageObservation>& observations,
                          const std::vector<ControlPoint>& control_points,
                          const std::optional<CameraIntrinsics>& camera,
                          const std::string& source_name, const ObservationCheckOptions& options) {
  std::set<std::string> control_ids;
  for (const ControlPoint& point : control_points) control_ids.insert(point.id);
  std::map<std::string, std::set<std::string>> images_by_other_id;
  for (const ImageObservation& observation : observations) {
    if (!control_ids.contains(observation.point_id)) {
      images_by_other_id[observation.point_id].insert(observation.image_name);
    }
  }

  std::vector<InputError> errors;
  for (const ImageObservation& observation : observations) {
    const auto other = images_by_other_id.find(observation.point_id);
    if (other != images_by_other_id.end()) {
      if (!options.allow_tie_points) {
        errors.emplace_back(source_name, observation.source_line, "column point_id",
                            "unknown control point " + Quoted(observation.point_id));
      } else if (other->second.size() < 2) {
        errors.emplace_back(source_name, observation.source_line, "column point_id",
                            Quoted(observation.point_id) +
                                " is no control point, and as a tie point it is observed in one "
                                "image only");
      }
    }
    if (camera && !camera->ContainsPixel(observation.pixel_px)) {
      const double u_px = observation.pixel_px.x();
      const bool u_inside = u_px >= -0.5 && u_px < camera->width_px - 0.5;
      errors.emplace_back(
          source_name, observation.source_line, u_inside ? "column v_px" : "column u_px",
          "pixel (" + FormatDouble(observation.pixel_px.x()) + ", " +
              FormatDouble(observation.pixel_px.y()) + ") lies outside the " +
              std::to_string(camera->width_px) + " x " + std::to_string(camera->height_px) +
              " px image (u_px in [-0.5, " + FormatDouble(camera->width_px - 0.5) +
              "), v_px in [-0.5, " + FormatDouble(camera->height_px - 0.5) + "))");
    }
  }
  if (!errors.empty()) throw InputErrorList(source_name, std::move(errors));
}

void WriteControlPointsCsv(std::ostream& out, const std::vector<ControlPoint>& control_points) {
  bool any_sigma = false;
  for (const ControlPoint& point : control_points) {
    const std::string what = "WriteControlPointsCsv: point " + Quoted(point.id);
    if (point.id.empty()) throw std::invalid_argument("WriteControlPointsCsv: empty point id");
    for (int axis = 0; axis < 3; ++axis) CheckFinite(point.point_in_world_m[axis], what);
    if (point.has_sigma) {
      for (int axis = 0; axis < 3; ++axis)
        CheckSigma(point.sigma_in_world_m[axis], what + " sigma");
    }
    any_sigma = any_sigma || point.has_sigma;
  }
  out << "# control points in the campaign's world frame; coordinates and 1-sigma in metres\n";
  std::vector<std::string> fields = {"id", "x_m", "y_m", "z_m"};
  if (any_sigma) fields.insert(fields.end(), {"sigma_x_m", "sigma_y_m", "sigma_z_m"});
  WriteCsvRecord(out, fields);
  for (const ControlPoint& point : control_points) {
    fields = {point.id};
    for (int axis = 0; axis < 3; ++axis)
      fields.push_back(FormatDouble(point.point_in_world_m[axis]));
    if (any_sigma) {
      for (int axis = 0; axis < 3; ++axis) {
        fields.push_back(point.has_sigma ? FormatDouble(point.sigma_in_world_m[axis]) : "");
      }
    }
    WriteCsvRecord(out, fields);
  }
  CheckStream(out, "WriteControlPointsCsv");
}

void WriteObservationsCsv(std::ostream& out, const std::vector<ImageObservation>& observations) {
  bool any_sigma = false;
  for (const ImageObservation& observation : observations) {
    const std::string what = "WriteObservationsCsv: point " + Quoted(observation.point_id) +
                             " in image " + Quoted(observation.image_name);
    if (observation.image_name.empty() || observation.point_id.empty()) {
      throw std::invalid_argument(what + ": empty image name or point id");
    }
    if (HasFolder(observation.image_name)) {
      throw std::invalid_argument(what + ": the image name contains a folder");
    }
    CheckFinite(observation.pixel_px.x(), what + " u_px");
    CheckFinite(observation.pixel_px.y(), what + " v_px");
    if (observation.has_sigma) CheckSigma(observation.sigma_px, what + " sigma_px");
    any_sigma = any_sigma || observation.has_sigma;
  }
  out << "# image observations; pixels with the centre of the top-left pixel at (0, 0), u right, "
         "v down\n";
  std::vector<std::string> fields = {"image", "point_id", "u_px", "v_px"};
  if (any_sigma) fields.emplace_back("sigma_px");
  WriteCsvRecord(out, fields);
  for (const ImageObservation& observation : observations) {
    fields = {observation.image_name, observation.point_id, FormatDouble(observation.pixel_px.x()),
              FormatDouble(observation.pixel_px.y())};
    if (any_sigma)
      fields.push_back(observation.has_sigma ? FormatDouble(observation.sigma_px) : "");
    WriteCsvRecord(out, fields);
  }
  CheckStream(out, "WriteObservationsCsv");
}

}  // namespace boresight
