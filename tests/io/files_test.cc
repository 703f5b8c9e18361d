// The bounded reader (rrl/io/files.h): folders, devices, large files and pipes.

#include "rrl/io/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "test_util.h"

namespace rrl::io {
namespace {

namespace fs = std::filesystem;

using Scratch = rrl::testing::ScratchFolder;
using testing::has;
using testing::refusal;

TEST_F(Scratch, ReaderIsBoundedAndNamesWhatItRefuses) {
  fs::create_directory(at("folder"));
  EXPECT_TRUE(has(refusal([&] { read_file(at("folder")); }), "is a folder"));
  put("big", std::string(2000, 'x'));
  EXPECT_TRUE(has(refusal([&] { read_file(at("big"), 1000); }), "larger than"));
  EXPECT_EQ(read_file(at("big"), 2000).size(), 2000u);
  if (fs::exists("/dev/zero")) {
    EXPECT_TRUE(has(refusal([&] { read_file("/dev/zero"); }), "device"));
  }
  // A pipe is read as it comes, and bounded the same way.
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  std::thread writer(
      [&] { std::ofstream(at("fifo")) << std::string(5000, 'y'); });  // < a pipe's buffer
  EXPECT_TRUE(has(refusal([&] { read_file(at("fifo"), 4096); }), "larger than"));
  writer.join();
}

}  // namespace
}  // namespace rrl::io
