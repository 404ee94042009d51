#include "framebuffer/word.hpp"
#include <gtest/gtest.h>
TEST(Word, Placeholder) { EXPECT_EQ(fb76::DepthWord::from_real(1.0).bits(), 65535); }
