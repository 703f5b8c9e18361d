// A unit file (rrl/io/unit_file.h, docs/FORMATS.md#unit-files) is verified as the claim it makes.

#include "rrl/io/unit_file.h"

#include <gtest/gtest.h>

#include <string>

#include "test_util.h"

namespace rrl::io {
namespace {

using testing::has;
using testing::refusal;

TEST(UnitFile, IsVerifiedAsTheClaimItMakes) {
  const std::string d = study_digest("prog", {{"trials", 5}});
  const std::string text = unit_file_text("seed-2", d, "{\"t_up\": [1.5]}");
  EXPECT_EQ(verified_unit_result(text, "u", "seed-2", d), "{\"t_up\":[1.5]}");
  EXPECT_TRUE(has(refusal([&] { verified_unit_result(text, "u", "seed-3", d); }),
                  "not the unit file of unit seed-3"));
  const std::string other = study_digest("prog", {{"trials", 6}});
  EXPECT_NE(other, d);
  EXPECT_NE(study_digest("other", {{"trials", 5}}), d);
  EXPECT_TRUE(
      has(refusal([&] { verified_unit_result(text, "u", "seed-2", other); }), "another study"));
  std::string changed = text;
  changed.replace(changed.find("1.5"), 3, "2.5");
  EXPECT_TRUE(has(refusal([&] { verified_unit_result(changed, "u", "seed-2", d); }), "checksum"));
  EXPECT_TRUE(has(refusal([&] { verified_unit_result(text.substr(0, 40), "u", "seed-2", d); }),
                  "not JSON"));
  EXPECT_TRUE(has(refusal([&] { verified_unit_result("", "u", "seed-2", d); }), "empty"));
  const std::string v1 = R"({"format":"rrl-unit","version":1,"unit":"seed-2","result":{}})";
  EXPECT_TRUE(has(refusal([&] { verified_unit_result(v1, "u", "seed-2", d); }), "version"));
}

}  // namespace
}  // namespace rrl::io
