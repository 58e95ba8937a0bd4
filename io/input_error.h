// InputError: the one exception type for invalid input files, and InputErrorList, several of them
// reported together.
//
// An InputError names where the problem is (the source, usually a file name, and the 1-based line
// number, 0 for the whole file), what is wrong (a column or key) and why. what() reads
//   source:line: key: reason       e.g. "observations.csv:17: column u_px: 'abc' is not a number"
// with the line left out when it is 0 and the key left out when it is empty
// ("camera.yaml: fx_px: missing required key", "control_points.csv: file is empty").
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace boresight {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, int line, std::string key, std::string reason)
      : std::runtime_error(Format(source, line, key, reason)),
        source_(std::move(source)),
        line_(line),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  // File (or stream) name the problem was found in.
  [[nodiscard]] const std::string& source() const { return source_; }
  // 1-based line number; 0 when the problem concerns the whole file.
  [[nodiscard]] int line() const { return line_; }
  // Column ("column u_px") or key ("fx_px"); empty when neither applies.
  [[nodiscard]] const std::string& key() const { return key_; }
  // What is wrong, in words.
  [[nodiscard]] const std::string& reason() const { return reason_; }

  // The what() text for these parts.
  static std::string Format(const std::string& source, int line, const std::string& key,
                            const std::string& reason) {
    std::string text = source;
    if (line > 0) {
      text += ':';
      text += std::to_string(line);
    }
    text += ": ";
    if (!key.empty()) {
      text += key;
      text += ": ";
    }
    text += reason;
    return text;
  }

 private:
  std::string source_;
  int line_;
  std::string key_;
  std::string reason_;
};

// Several input problems found together (for example by a cross-check of two files), thrown at
// once so that the user sees all of them. It is an InputError about the whole source (line 0)
// whose reason lists every problem, one per line:
//   observations.csv: 2 problems:
//     observations.csv:5: column point_id: unknown control point 'P9'
//     observations.csv:8: column u_px: pixel (6100, 20) lies outside the 6000 x 4000 px image ...
class InputErrorList : public InputError {
 public:
  // `errors` must not be empty.
  InputErrorList(std::string source, std::vector<InputError> errors)
      : InputError(std::move(source), 0, "", Summary(errors)), errors_(std::move(errors)) {}

  // The individual problems, in the order they were found.
  [[nodiscard]] const std::vector<InputError>& errors() const { return errors_; }

 private:
  static std::string Summary(const std::vector<InputError>& errors) {
    std::string text =
        std::to_string(errors.size()) + (errors.size() == 1 ? " problem:" : " problems:");
    for (const InputError& error : errors) {
      text += "\n  ";
      text += error.what();
    }
    return text;
  }

  std::vector<InputError> errors_;
};

}  // namespace boresight
