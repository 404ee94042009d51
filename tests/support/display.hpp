// The viewer's window tests need an X display (tests/support/with_xvfb.sh gives each one its
// own). Where FB76_REQUIRE_DISPLAY is set (CI) a missing display fails the test, never skips it.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>

namespace fb76::test {

// Call from SetUp(): a skip or a failure there keeps the test's body from running.
inline void require_display() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return;
  if (std::getenv("FB76_REQUIRE_DISPLAY")) FAIL() << "no DISPLAY: the viewer tests must run (xvfb-run)";
  GTEST_SKIP() << "no DISPLAY";
}

}  // namespace fb76::test
