// The output layer (rrl/io/output.h), the bounded reader and the number rule (rrl/io/text.h):
// docs/RELIABILITY.md. FIFOs and symlinks are made in a scratch folder.

#include "rrl/io/output.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "rrl/io/files.h"
#include "rrl/io/json.h"
#include "rrl/io/memory.h"
#include "rrl/io/provenance.h"
#include "rrl/io/sha256.h"
#include "rrl/io/text.h"
#include "rrl/io/unit_file.h"
#include "rrl/learn/ngnet_learner.h"
#include "rrl/recipes/cart_pole_swing_up.h"
#include "rrl/recipes/pendulum_swing_up.h"
#include "test_util.h"

namespace rrl::io {
namespace {

namespace fs = std::filesystem;

using Scratch = rrl::testing::ScratchFolder;

// The message of the std::invalid_argument `f` throws ("" if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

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

// FIPS 180-2's examples (appendix B) and the padding's edge (55 and 56 bytes: one or two
// blocks of tail).
TEST(Sha256, GivesTheStandardsDigests) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_NE(sha256_hex(std::string(55, 'a')), sha256_hex(std::string(56, 'a')));
}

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

TEST(MemoryCheck, RefusesBeyondHalfOfWhatIsAvailable) {
  const MemoryLimit m = available_memory();
  ASSERT_GT(m.bytes, 0u);
  EXPECT_NO_THROW(check_memory(0.4 * m.bytes, "run"));
  const std::string why = refusal([&] { check_memory(0.6 * m.bytes, "run"); });
  EXPECT_TRUE(has(why, "run would need about")) << why;
  EXPECT_TRUE(has(why, m.source)) << why;
}

#if !defined(__SANITIZE_ADDRESS__)
// learner_memory_bytes against the allocator's count of what constructing a learner and running
// a trial took (mallinfo2: heap chunks and mmapped blocks). kEstimateTolerance: the estimate
// leaves out the small vectors (axes, geometry) and the allocator's chunk overhead.
template <class Recipe>
void ExpectEstimateMatchesHeap(const learn::LearnerSettings& settings) {
  constexpr double kEstimateTolerance = 0.2;
  typename Recipe::Problem task;
  const auto before = ::mallinfo2();
  auto learner = learn::make_ngnet_learner(task, Recipe::architecture(), settings, 1);
  learner.run_trial(task.initial_state(learner.rng()), {learn::Mode::kLearn, 0});
  const auto after = ::mallinfo2();
  const double heap = static_cast<double>(after.uordblks + after.hblkhd) -
                      static_cast<double>(before.uordblks + before.hblkhd);
  EXPECT_NEAR(learn::learner_memory_bytes(learner) / heap, 1.0, kEstimateTolerance)
      << "estimate " << learn::learner_memory_bytes(learner) << " bytes, heap " << heap;
}
TEST(MemoryCheck, LearnerEstimateMatchesTheHeap) {
  ExpectEstimateMatchesHeap<recipes::PendulumSwingUpRecipe>(
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust));
  ExpectEstimateMatchesHeap<recipes::PendulumSwingUpRecipe>(
      recipes::PendulumSwingUpRecipe::default_settings(learn::Scheme::kActorDisturberCritic));
  ExpectEstimateMatchesHeap<recipes::CartPoleSwingUpRecipe>(
      recipes::CartPoleSwingUpRecipe::default_settings(learn::Scheme::kValueGradientRobust));
}
#endif

}  // namespace
}  // namespace rrl::io
