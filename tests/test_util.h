#pragma once
// Shared helpers of the test suite: matrix comparison with a readable failure, central finite
// differences of a plant's flow, and a scratch folder per test.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rrl/plant/plant.h"

namespace rrl::testing {

/// |a - b| <= tol·max(1, |b|) entry by entry; on failure prints both matrices.
template <class A, class B>
::testing::AssertionResult MatricesNear(const Eigen::MatrixBase<A>& a,
                                        const Eigen::MatrixBase<B>& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size mismatch " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) {
      const double scale = std::max(1.0, std::abs(b(i, j)));
      if (!(std::abs(a(i, j) - b(i, j)) <= tol * scale)) {
        std::ostringstream s;
        s << "entry (" << i << "," << j << ") differs by " << std::abs(a(i, j) - b(i, j)) << " > "
          << tol << "·" << scale << "\nfirst:\n"
          << a << "\nsecond:\n"
          << b;
        return ::testing::AssertionFailure() << s.str();
      }
    }
  return ::testing::AssertionSuccess();
}

/// Central differences of the flow with respect to all of (x, u, w), step h per coordinate.
template <class Plant>
Eigen::MatrixXd CentralDifferenceJacobian(const Plant& plant, const plant::StateOf<Plant>& x,
                                          const plant::ControlOf<Plant>& u,
                                          const plant::DisturbanceOf<Plant>& w, double h) {
  constexpr int n = Plant::kStates, m = Plant::kControls, l = Plant::kDisturbances;
  Eigen::Matrix<double, n + m + l, 1> z;
  z << x, u, w;
  Eigen::MatrixXd J(n, n + m + l);
  for (int k = 0; k < n + m + l; ++k) {
    auto zp = z, zm = z;
    zp[k] += h;
    zm[k] -= h;
    const plant::StateOf<Plant> fp =
        plant::flow(plant, plant::StateOf<Plant>(zp.template head<n>()),
                    plant::ControlOf<Plant>(zp.template segment<m>(n)),
                    plant::DisturbanceOf<Plant>(zp.template tail<l>()));
    const plant::StateOf<Plant> fm =
        plant::flow(plant, plant::StateOf<Plant>(zm.template head<n>()),
                    plant::ControlOf<Plant>(zm.template segment<m>(n)),
                    plant::DisturbanceOf<Plant>(zm.template tail<l>()));
    J.col(k) = (fp - fm) / (2.0 * h);
  }
  return J;
}

/// A fixture with a fresh scratch folder dir_ (under the system's temporary folder), removed with
/// everything in it after the test.
class ScratchFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "rrl_test.XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// The path of `name` in the folder.
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `text` to `name` in the folder.
  void put(const std::string& name, const std::string& text) const {
    std::ofstream(at(name)) << text;
  }
  /// Every entry of the folder, hidden ones included, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::filesystem::path dir_;
};

}  // namespace rrl::testing
