// Strict conversions between numbers and text, shared by every plain-text reader and writer.
//
// Parsing uses std::from_chars: the whole text must be a number (no spaces, no trailing
// characters, no hexadecimal), an optional single leading '+' is accepted, and NaN or infinity in
// any spelling ("nan", "inf", "infinity", YAML's ".nan" and ".inf") is rejected. Formatting gives
// the shortest text that parses back to the very same double (std::to_chars), so
// ParseFiniteDouble(FormatDouble(x)) == x for every finite x. Numbers carry no unit here; the
// callers name them.
#pragma once

#include <string>
#include <string_view>

namespace boresight {

// Parses `text` as a finite double into *value. On failure returns false and sets *reason to a
// sentence naming the text, e.g. "'abc' is not a number", "'nan' is not a finite number",
// "'1e999' is out of the range of a double", "empty, a number is required".
bool ParseFiniteDouble(std::string_view text, double* value, std::string* reason);

// Parses `text` as a decimal int into *value, with the same rules and reasons as above
// ("'12.5' is not an integer").
bool ParseInt(std::string_view text, int* value, std::string* reason);

// Shortest round-trip text of a double ("0.1", "1e+22", "-0"); "nan"/"inf" for non-finite values.
std::string FormatDouble(double value);

}  // namespace boresight
