// The number rule of the command line and the files (rrl/io/text.h;
// docs/RELIABILITY.md#numbers-and-names).

#include "rrl/io/text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace rrl::io {
namespace {

using testing::has;
using testing::refusal;

TEST(NumberRule, AcceptsOnlyPlainDecimalNumbers) {
  for (const char* ok : {"1", "-2.5", "1e-3", "1E+3", ".5", "5.", "0", "-0.0"})
    EXPECT_NO_THROW(parse_number(ok, "x")) << ok;
  for (const char* bad : {"", " 1", "1 ", "+1", "0x10", "inf", "nan", "1e", "e5", "1.2.3", "--1"})
    EXPECT_TRUE(has(refusal([&] { parse_number(bad, "x"); }), "is not a number")) << bad;
  EXPECT_TRUE(has(refusal([&] { parse_number("1e999", "x"); }), "too large"));
  EXPECT_TRUE(has(refusal([&] { parse_number("1e-400", "x"); }), "too close to 0"));
  EXPECT_EQ(parse_number("0e-999", "x"), 0.0);
  EXPECT_GT(parse_number("4.9e-324", "x"), 0.0);  // the smallest subnormal is a number
  std::uint64_t whole = 0;
  std::string why;
  EXPECT_TRUE(read_whole("18446744073709551615", &whole, &why));
  EXPECT_EQ(whole, UINT64_MAX);
  EXPECT_FALSE(read_whole("18446744073709551616", &whole, &why));
  EXPECT_TRUE(has(why, "too large")) << why;
  EXPECT_FALSE(read_whole("-1", &whole, &why));
  EXPECT_TRUE(has(why, "not a whole number")) << why;
}

TEST(NumberRule, MessagesStayOnOneLine) {
  EXPECT_EQ(one_line("a\nb\tc\x1b"), "a\\nb\\tc\\x1b");
  EXPECT_EQ(quoted(std::string(100, 'z')).size(), 60u + 5u);  // 'z...z...'
}

}  // namespace
}  // namespace rrl::io
