// Test helper: asserts that a call throws an InputError at a given source, line and key.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "io/input_error.h"

namespace boresight {

// Success when `call` throws an InputError with exactly this source, line and key, whose reason
// contains `reason_part`, and whose what() starts with the "source:line: key: " prefix (line and
// key left out when 0 or empty). The failure message shows what was thrown instead.
inline ::testing::AssertionResult ThrowsInputError(const std::function<void()>& call,
                                                   const std::string& source, int line,
                                                   const std::string& key,
                                                   const std::string& reason_part) {
  try {
    call();
  } catch (const InputError& error) {
    const std::string prefix = InputError::Format(source, line, key, "");
    const std::string what = error.what();
    if (error.source() != source || error.line() != line || error.key() != key ||
        what.rfind(prefix, 0) != 0 || error.reason().find(reason_part) == std::string::npos) {
      return ::testing::AssertionFailure()
             << "expected \"" << prefix << "..." << reason_part << "...\", got \"" << what << "\"";
    }
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << error.what();
  }
  return ::testing::AssertionFailure() << "nothing thrown";
}

}  // namespace boresight
