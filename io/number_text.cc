#include "io/number_text.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace boresight {
namespace {

std::string Quoted(std::string_view text) {
  std::string quoted(1, '\'');
  quoted += text;
  quoted += '\'';
  return quoted;
}

// True for the spellings of NaN and infinity that C, C++ and YAML use, with an optional sign.
bool IsNonFiniteSpelling(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (!text.empty() && text.front() == '.') text.remove_prefix(1);
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "nan" || lower.starts_with("nan(") || lower == "inf" || lower == "infinity";
}

// Removes one leading '+' when a digit or '.' follows (std::from_chars does not accept it).
std::string_view StripPlus(std::string_view text) {
  if (text.size() >= 2 && text.front() == '+' &&
      (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.')) {
    text.remove_prefix(1);
  }
  return text;
}

}  // namespace

bool ParseFiniteDouble(std::string_view text, double* value, std::string* reason) {
  if (text.empty()) {
    *reason = "empty, a number is required";
    return false;
  }
  if (IsNonFiniteSpelling(text)) {
    *reason = Quoted(text) + " is not a finite number";
    return false;
  }
  const std::string_view digits = StripPlus(text);
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (error == std::errc::result_out_of_range && end == digits.data() + digits.size()) {
    *reason = Quoted(text) + " is out of the range of a double";
    return false;
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    *reason = Quoted(text) + " is not a number";
    return false;
  }
  if (!std::isfinite(parsed)) {
    *reason = Quoted(text) + " is not a finite number";
    return false;
  }
  *value = parsed;
  return true;
}

bool ParseInt(std::string_view text, int* value, std::string* reason) {
  if (text.empty()) {
    *reason = "empty, an integer is required";
    return false;
  }
  const std::string_view digits = StripPlus(text);
  int parsed = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (error == std::errc::result_out_of_range) {
    *reason = Quoted(text) + " is out of the range of an int";
    return false;
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    double as_double = 0.0;
    std::string ignored;
    *reason = Quoted(text) + (ParseFiniteDouble(text, &as_double, &ignored) ? " is not an integer"
                                                                            : " is not a number");
    return false;
  }
  *value = parsed;
  return true;
}

std::string FormatDouble(double value) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) throw std::logic_error("FormatDouble: buffer too small");
  return std::string(buffer.data(), end);
}

}  // namespace boresight
