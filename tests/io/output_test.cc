// The output layer (rrl/io/output.h): result files and run folders (docs/RELIABILITY.md). FIFOs
// and symlinks are made in a scratch folder.

#include "rrl/io/output.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "rrl/io/files.h"
#include "rrl/io/json.h"
#include "rrl/io/provenance.h"
#include "rrl/io/sha256.h"
#include "rrl/io/text.h"
#include "rrl/io/unit_file.h"
#include "test_util.h"

namespace rrl::io {
namespace {

namespace fs = std::filesystem;

using Scratch = rrl::testing::ScratchFolder;

using testing::has;
using testing::refusal;

TEST_F(Scratch, ResultFileRefusesWhatIsNotARegularFile) {
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  put("target", "keep");
  fs::create_symlink(at("target"), at("link"));
  fs::create_directory(at("folder"));
  EXPECT_TRUE(has(refusal([&] { check_result_file(at("fifo"), {}, "--trace"); }), "FIFO"));
  EXPECT_TRUE(has(refusal([&] { check_result_file(at("link"), {}, "--trace"); }), "symbolic link"));
  EXPECT_TRUE(has(refusal([&] { check_result_file(at("folder"), {}, "--trace"); }), "folder"));
  // The writer itself refuses too (a check before the work cannot see a later swap).
  EXPECT_TRUE(has(refusal([&] { write_file_atomically(at("fifo"), "x"); }), "FIFO"));
  EXPECT_TRUE(has(refusal([&] { write_file_atomically(at("link"), "x"); }), "symbolic link"));
  EXPECT_TRUE(fs::is_fifo(at("fifo")));
  EXPECT_TRUE(fs::is_symlink(at("link")));
  EXPECT_EQ(read_file(at("target")), "keep");
}

TEST_F(Scratch, ResultFileRefusesAnInputOfTheRunByAnyName) {
  put("controller.json", "{}");
  fs::create_hard_link(at("controller.json"), at("hard.json"));
  const std::vector<std::string> inputs = {at("controller.json")};
  EXPECT_TRUE(has(refusal([&] { check_result_file(at("controller.json"), inputs, "--trace"); }),
                  "input file"));
  EXPECT_TRUE(
      has(refusal([&] { check_result_file(at("hard.json"), inputs, "--trace"); }), "input file"));
  EXPECT_EQ(refusal([&] { check_result_file(at("other.csv"), inputs, "--trace"); }), "");
  put("old.csv", "old");
  EXPECT_EQ(refusal([&] { check_result_file(at("old.csv"), inputs, "--trace"); }), "");
  EXPECT_TRUE(
      has(refusal([&] { check_result_file(at("missing/t.csv"), inputs, "--trace"); }), "missing"));
  EXPECT_TRUE(
      has(refusal([&] { check_result_file("/proc/rrl/t.csv", inputs, "--trace"); }), "/proc/rrl"));
}

TEST_F(Scratch, RunFolderRecordsTheRunAndRefusesASecondOne) {
  const std::string out = at("a/b/run");
  RunFolder::Options o{
      "--out", "prog", {"prog", "--out", out}, {"c-*.json", "summary.json"}, false, {{"eta", 10.0}},
      false,   nullptr};
  {
    RunFolder folder(out, o);
    folder.write("c-0.json", "{}\n");
    folder.write("summary.json", "{}\n");
    folder.finish("complete");
  }
  const json record = json::parse(read_file(out + "/.rrl-run.json"));
  EXPECT_EQ(record["state"], "complete");
  EXPECT_EQ(record["files"], json({"c-0.json", "summary.json"}));
  EXPECT_EQ(record["provenance"], rrl::io::provenance({"prog", "--out", out}));  // the files'
  EXPECT_EQ(record["settings"], json({{"eta", 10.0}}));
  EXPECT_TRUE(has(refusal([&] { RunFolder again(out, o); }), "--replace"));
  EXPECT_EQ(read_file(out + "/c-0.json"), "{}\n");
  // --replace: the earlier run's files go, a foreign file stays.
  put("a/b/run/notes.txt", "mine");
  o.replace = true;
  {
    RunFolder folder(out, o);
    EXPECT_FALSE(fs::exists(out + "/c-0.json"));
    folder.write("summary.json", "{\"new\": 1}\n");
    folder.finish("complete");
  }
  EXPECT_EQ(read_file(out + "/notes.txt"), "mine");
  EXPECT_EQ(read_file(out + "/summary.json"), "{\"new\": 1}\n");
}

TEST_F(Scratch, RunFolderIsLockedForTheRunsLife) {
  const RunFolder::Options o{"--out", "prog", {}, {"x.csv"}, false, nullptr, false, nullptr};
  RunFolder first(at("run"), o);
  EXPECT_TRUE(has(refusal([&] { RunFolder second(at("run"), o); }), "in use"));
}

TEST_F(Scratch, AFailedRunLeavesNoPartOfItself) {
  const RunFolder::Options o{"--out", "prog",  {},    {"x.csv", "y.csv"},
                             false,   nullptr, false, nullptr};
  { RunFolder nothing_written(at("fresh/run"), o); }  // e.g. refused after the claim
  EXPECT_FALSE(fs::exists(at("fresh")));              // the folders it made are gone
  {
    RunFolder half(at("run"), o);
    half.write("x.csv", "1\n");  // then a write fails: no finish()
  }
  EXPECT_FALSE(fs::exists(at("run/x.csv")));
  EXPECT_EQ(json::parse(read_file(at("run/.rrl-run.json")))["state"], "failed");
}

TEST_F(Scratch, KeptUnitsSurviveAFailureAndAResumeOfTheSameStudyAdoptsThem) {
  RunFolder::Options o{"--out", "prog",  {},    {"x.csv", "unit-*.json"},
                       false,   nullptr, false, {{"trials", 5}}};
  const std::string digest = study_digest("prog", o.study);
  {
    RunFolder killed(at("run"), o);
    EXPECT_EQ(killed.study_digest(), digest);
    killed.keep("unit-a.json", unit_file_text("a", digest, "{\"v\":1}"));
    killed.write("x.csv", "1\n");  // then the run fails: no finish()
  }
  EXPECT_TRUE(fs::exists(at("run/unit-a.json")));  // a finished unit stays
  EXPECT_FALSE(fs::exists(at("run/x.csv")));       // the rest of the run is gone
  // as a kill between a unit and its record leaves one
  put("run/unit-b.json", unit_file_text("b", digest, "{\"v\":2}"));
  o.resume = true;
  {
    RunFolder resumed(at("run"), o);
    EXPECT_EQ(resumed.adopted_units(),
              (std::map<std::string, std::string>{{"a", "{\"v\":1}"}, {"b", "{\"v\":2}"}}));
    resumed.finish("complete");
  }
  const json record = json::parse(read_file(at("run/.rrl-run.json")));
  EXPECT_EQ(record["units"], json::array({"unit-a.json", "unit-b.json"}));
  EXPECT_EQ(record["study"], json({{"trials", 5}}));
  EXPECT_EQ(record["study_digest"], digest);
  o.study = {{"trials", 6}};
  EXPECT_TRUE(has(refusal([&] { RunFolder other(at("run"), o); }), "another study"));
  o.program = "other";
  EXPECT_TRUE(has(refusal([&] { RunFolder other(at("run"), o); }), "another program"));
  o.resume = false;
  EXPECT_TRUE(has(refusal([&] { RunFolder plain(at("run"), o); }), "earlier run"));
  EXPECT_TRUE(fs::exists(at("run/unit-a.json")));  // refused: nothing removed
}

TEST_F(Scratch, ARefusedResumeChangesNothingAndTheUnitIsNamed) {
  RunFolder::Options o{"--out", "prog",  {},    {"x.csv", "unit-*.json"},
                       false,   nullptr, false, {{"trials", 5}}};
  {
    RunFolder first(at("run"), o);
    first.keep("unit-a.json", unit_file_text("a", first.study_digest(), "{}"));
    first.write("x.csv", "1\n");
    first.finish("interrupted");
  }
  put("run/unit-b.json", unit_file_text("b", study_digest("prog", {{"trials", 4}}), "{}"));
  const std::string record = read_file(at("run/.rrl-run.json"));
  o.resume = true;
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "unit-b.json"));
  o.check_unit = [](const std::string& id, const std::string&) {
    if (id == "a") throw std::invalid_argument("t_up out of range");
  };
  fs::remove(at("run/unit-b.json"));
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "unit-a.json: t_up out of range"));
  EXPECT_EQ(read_file(at("run/.rrl-run.json")), record);
  EXPECT_EQ(read_file(at("run/x.csv")), "1\n");
}

TEST_F(Scratch, AFailedReplacementPutsTheEarlierRunBack) {
  RunFolder::Options o{"--out", "prog",  {},    {"x.csv", "y.csv", "unit-*.json"},
                       false,   nullptr, false, {{"trials", 5}}};
  {
    RunFolder first(at("run"), o);
    first.write("x.csv", "old x\n");
    first.write("y.csv", "old y\n");
    first.keep("unit-a.json", unit_file_text("a", first.study_digest(), "{}"));
    first.finish("complete");
  }
  const std::string record = read_file(at("run/.rrl-run.json"));
  o.replace = true;
  o.study = {{"trials", 6}};
  {
    RunFolder second(at("run"), o);
    second.keep("unit-a.json", unit_file_text("a", second.study_digest(), "{}"));
    second.write("x.csv", "new x\n");
    // set aside while the run works, removed only at finish()
    EXPECT_FALSE(fs::exists(at("run/y.csv")));
    EXPECT_EQ(read_file(at("run/.rrl-replaced/y.csv")), "old y\n");
  }  // fails: no finish()
  EXPECT_EQ(read_file(at("run/x.csv")), "old x\n");
  EXPECT_EQ(read_file(at("run/y.csv")), "old y\n");
  EXPECT_EQ(read_file(at("run/.rrl-run.json")), record);
  EXPECT_EQ(verified_unit_result(read_file(at("run/unit-a.json")), "u", "a",
                                 study_digest("prog", {{"trials", 5}})),
            "{}");
  EXPECT_FALSE(fs::exists(at("run/.rrl-replaced")));
  {
    RunFolder third(at("run"), o);
    third.write("x.csv", "new x\n");
    third.finish("complete");
  }
  EXPECT_EQ(read_file(at("run/x.csv")), "new x\n");
  EXPECT_FALSE(fs::exists(at("run/y.csv")));  // the earlier run's, not written again
  EXPECT_FALSE(fs::exists(at("run/unit-a.json")));
  EXPECT_FALSE(fs::exists(at("run/.rrl-replaced")));
}

TEST_F(Scratch, ReplaceRefusesBeforeRemovingInputsFoldersOrWhatABadRecordClaims) {
  RunFolder::Options o{"--out", "prog", {}, {"x-*.csv"}, false, nullptr, false, nullptr};
  {
    RunFolder first(at("run"), o);
    first.write("x-1.csv", "1\n");
    first.finish("complete");
  }
  o.replace = true;
  o.inputs = {at("run/x-1.csv")};
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "an input of this run"));
  o.inputs.clear();
  fs::create_directory(at("run/x-2.csv"));
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "x-2.csv is a folder"));
  fs::remove(at("run/x-2.csv"));
  const std::string good = read_file(at("run/.rrl-run.json"));
  json bad = json::parse(good);
  bad["outputs"] = {"*"};
  put("run/.rrl-run.json", bad.dump());
  put("run/notes.txt", "mine\n");
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "outputs"));
  bad["outputs"] = {"x-*.csv"};
  bad["files"] = {"../elsewhere"};
  put("run/.rrl-run.json", bad.dump());
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "elsewhere"));
  put("run/.rrl-run.json", "{\"format\": ");
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "not JSON"));
  EXPECT_EQ(read_file(at("run/x-1.csv")), "1\n");
  EXPECT_EQ(read_file(at("run/notes.txt")), "mine\n");
}

TEST_F(Scratch, ARunLayerFileThatIsAFifoIsRefusedWithoutWaiting) {
  fs::create_directory(at("run"));
  ASSERT_EQ(::mkfifo(at("run/.rrl-run.json").c_str(), 0600), 0);
  const RunFolder::Options o{"--out", "prog", {}, {"x.csv"}, true, nullptr, false, nullptr};
  EXPECT_TRUE(has(refusal([&] { RunFolder r(at("run"), o); }), "a FIFO"));
  EXPECT_TRUE(has(refusal([&] { read_regular_file(at("run/.rrl-run.json")); }), "a FIFO"));
}

TEST_F(Scratch, RunFolderRefusesAFileAndAnUnwritablePlace) {
  put("file", "keep");
  const RunFolder::Options o{"--out", "prog", {}, {"x.csv"}, false, nullptr, false, nullptr};
  EXPECT_TRUE(has(refusal([&] { RunFolder f(at("file"), o); }), "not a folder"));
  EXPECT_TRUE(has(refusal([&] { RunFolder f("/proc/rrl-output-test", o); }), "/proc"));
  EXPECT_EQ(read_file(at("file")), "keep");
}

}  // namespace
}  // namespace rrl::io
