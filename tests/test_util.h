#pragma once
// Shared helpers of the test suite: matrix comparison with a readable failure and a scratch
// folder per test (central differences of a plant: rrl/plant/jacobian_check.h).

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

/// The message of the std::invalid_argument `f` throws ("" if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
/// Whether `text` holds `part`.
inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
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
