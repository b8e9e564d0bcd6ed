// What the tests that hold one Frame to another share.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "pipeline/frame.h"

namespace pipediff::test {

// Every byte of colour, depth and ids equal.
inline void expect_same_frame(const Frame& a, const Frame& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  EXPECT_TRUE(a.colour == b.colour) << what << ": colour differs";
  EXPECT_TRUE(a.depth == b.depth) << what << ": depth differs";
  EXPECT_TRUE(a.primitive == b.primitive) << what << ": primitive ids differ";
}

}  // namespace pipediff::test
