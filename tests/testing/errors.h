// Error capture for tests: the message of the InputError a call throws.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "lkcalib/common/error.h"

namespace lkcalib::testing {

// Runs `call`; the InputError's message, or a failed expectation and "" when it throws
// nothing (another exception propagates and fails the test).
template <typename Call>
std::string InputErrorOf(Call&& call) {
  try {
    call();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError, none was thrown";
  return "";
}

}  // namespace lkcalib::testing
