#include "exo/error.hpp"

#include <gtest/gtest.h>

TEST(InputError, MessageNamesFileLineAndField) {
  exo::InputError e({"walk.trc", 12, -1, -1, "Fy1"}, "not a number (\"abc\")");
  EXPECT_STREQ(e.what(), "walk.trc:line 12: field 'Fy1': not a number (\"abc\")");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.problem(), "not a number (\"abc\")");
}

TEST(InputError, ByteOffsetAndFrame) {
  exo::InputError e({"g.c3d", -1, 7, 512, "POINT:DATA"}, "truncated");
  EXPECT_STREQ(e.what(), "g.c3d:byte 512:frame 7: field 'POINT:DATA': truncated");
}
