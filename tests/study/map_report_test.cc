// What a robustness map's units add up to (rrl/study/map_report.h): per group and point the
// successes and tests summed over the group's controllers, the success rate, mean and spread of
// t_up over all their starts; per group and y the boundary's mean and range over the controllers
// that pass at their nominal x, the others counted.

#include "rrl/study/map_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rrl::study {
namespace {

using nlohmann::json;

json cell(int successes, std::vector<double> t_up) {
  return {{"successes", successes}, {"tests", static_cast<int>(t_up.size())}, {"t_up", t_up}};
}

TEST(MapReport, PointsSumOverTheGroupsControllersAndStarts) {
  // Two groups of two controllers, two conditions; cells controller-major.
  const std::vector<MapGroup> groups = {{"a", "A", {0, 1}}, {"b", "B", {2, 3}}};
  const std::vector<json> cells = {cell(1, {10, 2}),  cell(0, {1}),   // controller 0
                                   cell(2, {8, 9}),   cell(1, {7}),   // controller 1
                                   cell(0, {0, 0}),   cell(0, {0}),   // controller 2
                                   cell(2, {20, 20}), cell(1, {4})};  // controller 3
  const json points = map_points(groups, cells, 2, {{1.0, 0.1}, {2.0, 0.1}});
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0]["group"], 0);
  EXPECT_EQ(points[0]["x"], 1.0);
  EXPECT_EQ(points[0]["successes"], 3);  // 1 + 2
  EXPECT_EQ(points[0]["tests"], 4);
  EXPECT_DOUBLE_EQ(points[0]["success_rate"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(points[0]["mean_t_up"].get<double>(), (10 + 2 + 8 + 9) / 4.0);
  const double m = 29 / 4.0;
  const double sd = std::sqrt(
      ((10 - m) * (10 - m) + (2 - m) * (2 - m) + (8 - m) * (8 - m) + (9 - m) * (9 - m)) / 4);
  EXPECT_NEAR(points[0]["sd_t_up"].get<double>(), sd, 1e-12);
  EXPECT_EQ(points[1]["successes"], 1);  // group a at x = 2: 0 + 1 of 2
  EXPECT_EQ(points[3]["group"], 1);
  EXPECT_DOUBLE_EQ(points[3]["success_rate"].get<double>(), 0.5);
}

TEST(MapReport, CurvesAverageThePassingControllersAndCountTheOthers) {
  const std::vector<MapGroup> groups = {{"a", "A", {0, 1}}, {"b", "B", {2}}};
  const json fail = {{"found", false}, {"value", nullptr}};
  // per controller, per y (two y values)
  const std::vector<json> boundaries = {json{{"found", true}, {"value", 4.0}},
                                        json{{"found", true}, {"value", 3.0}},
                                        json{{"found", true}, {"value", 6.0}},
                                        fail,
                                        fail,
                                        fail};
  const json curves = map_curves(groups, boundaries, {0.0, 0.5});
  ASSERT_EQ(curves.size(), 4u);
  EXPECT_DOUBLE_EQ(curves[0]["mean"].get<double>(), 5.0);  // y = 0: 4 and 6
  EXPECT_EQ(curves[0]["min"], 4.0);
  EXPECT_EQ(curves[0]["max"], 6.0);
  EXPECT_EQ(curves[0]["failing_at_nominal"], 0);
  EXPECT_DOUBLE_EQ(curves[1]["mean"].get<double>(), 3.0);  // y = 0.5: controller 1 fails there
  EXPECT_EQ(curves[1]["failing_at_nominal"], 1);
  EXPECT_EQ(curves[1]["values"], json::array({3.0, nullptr}));
  EXPECT_TRUE(curves[2]["mean"].is_null());  // group b fails everywhere: no number
  EXPECT_EQ(curves[3]["failing_at_nominal"], 1);
  EXPECT_NE(boundary_csv(curves).find("1,0.5,nan,nan,nan,1\n"), std::string::npos);
}

}  // namespace
}  // namespace rrl::study
