// The settings' JSON form (io/settings.h) against the schema that files are checked with
// (schemas/settings.schema.json). What an absent setting means (files written before it
// existed) is said in the C++, SettingInfo::if_absent, and in the schema, its "default"; the
// readers (io::settings_from_json, scripts/compare_outputs.py) take it from there, so the two
// must agree.

#include "rrl/io/settings.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rrl/learn/settings.h"

namespace rrl {
namespace {

using nlohmann::json;

json settings_schema() {
  std::ifstream in(RRL_SCHEMAS_DIR "/settings.schema.json");
  EXPECT_TRUE(in) << RRL_SCHEMAS_DIR "/settings.schema.json";
  return json::parse(in);
}

TEST(SettingsSchema, DefaultsAreWhatAnAbsentSettingMeans) {
  const json properties = settings_schema().at("$defs").at("values").at("properties");
  int defaults = 0, if_absent = 0;
  for (const auto& p : properties.items()) defaults += p.value().contains("default");
  const learn::LearnerSettings start;
  learn::visit_settings(start, [&](const learn::SettingInfo& info, const auto&) {
    if (!info.in_files) return;
    ASSERT_TRUE(properties.contains(info.name)) << info.name << " is not in the schema";
    const json& property = properties.at(info.name);
    if (!info.if_absent) {
      EXPECT_FALSE(property.contains("default")) << info.name << " is never absent";
      return;
    }
    ++if_absent;
    ASSERT_TRUE(property.contains("default")) << info.name << ": the schema has no default";
    // The if_absent text as --setting reads it, and the schema's default as a file holds it.
    learn::LearnerSettings from_text = start;
    io::assign_setting(&from_text, info.name, std::string(info.if_absent), "if_absent");
    json file = io::to_json(start);
    file[info.name] = property.at("default");
    EXPECT_EQ(io::to_json(io::settings_from_json(file, "schema")), io::to_json(from_text))
        << info.name;
    // And a file without it reads as the same.
    file.erase(info.name);
    EXPECT_EQ(io::to_json(io::settings_from_json(file, "absent")), io::to_json(from_text))
        << info.name;
  });
  EXPECT_EQ(defaults, if_absent) << "a schema default without an if_absent in the C++";
  EXPECT_GT(if_absent, 0);
}

}  // namespace
}  // namespace rrl
