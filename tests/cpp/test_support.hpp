#pragma once
// Helpers shared by the C++ tests.

#include <gtest/gtest.h>

#include <string>

#include "chairnav/errors.hpp"

namespace chairnav::testing {

/// Expects `f()` to throw InvalidArgument whose message is exactly `message`.
template <class F>
void expect_throws_with(F&& f, const std::string& message) {
  try {
    f();
    FAIL() << "no exception, expected: " << message;
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

/// Expects `f()` to throw InvalidArgument whose message contains `needle`.
template <class F>
void expect_throw_message(F&& f, const std::string& needle) {
  try {
    f();
    FAIL() << "expected InvalidArgument containing '" << needle << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace chairnav::testing
