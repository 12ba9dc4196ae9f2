// StrategyFiles: a directory of strategy files loaded into a store;
// reload after an edit, an invalid edit keeps the running definition, a
// deleted file removes its name, duplicate names, and the watcher thread
// picking a change up by itself.
#include "service/strategy/strategy_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "absl/strings/str_cat.h"

namespace ss2d {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

class StrategyFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = absl::StrCat(::testing::TempDir(), "/strategy_files_", getpid(), "_",
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_shared<StrategyStore>();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes a file and moves its mtime forward, so that even two writes
  // within one clock tick look different to the loader.
  void Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    static int tick = 0;
    const auto when = std::filesystem::file_time_type::clock::now() + std::chrono::seconds(++tick);
    std::filesystem::last_write_time(path, when);
  }
  static std::string Variant(const std::string& name, double max_guard_dist) {
    return absl::StrCat("name: \"", name, "\"\nbase: \"rules\"\nparams {\n  goalie {\n",
                        "    max_guard_dist: ", max_guard_dist, "\n  }\n}\n");
  }
  std::unique_ptr<StrategyFiles> Open(absl::Duration poll = absl::ZeroDuration()) {
    absl::StatusOr<std::unique_ptr<StrategyFiles>> files =
        StrategyFiles::Open({dir_, poll}, store_);
    EXPECT_TRUE(files.ok()) << files.status();
    return files.ok() ? *std::move(files) : nullptr;
  }

  std::string dir_;
  std::shared_ptr<StrategyStore> store_;
};

TEST_F(StrategyFilesTest, MissingDirectoryIsAnError) {
  absl::StatusOr<std::unique_ptr<StrategyFiles>> files =
      StrategyFiles::Open({dir_ + "/nope", absl::ZeroDuration()}, store_);
  ASSERT_FALSE(files.ok());
  EXPECT_THAT(files.status().message(), HasSubstr("nope"));
}

TEST_F(StrategyFilesTest, LoadsGoodFilesAndReportsBadOnes) {
  Write("a.textproto", Variant("a", 7.0));
  Write("b.textproto", "name: \"b\"\nparams { goalie { max_guard_dist: oops } }\n");
  Write("notes.txt", "not a strategy");
  std::unique_ptr<StrategyFiles> files = Open();
  const StrategyFiles::Report& report = files->initial_report();
  EXPECT_THAT(report.loaded, ElementsAre("a"));
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].file, dir_ + "/b.textproto");
  EXPECT_EQ(report.errors[0].line, 2);
  ASSERT_NE(store_->Find("a"), nullptr);
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 7.0);
  EXPECT_EQ(store_->Find("a")->source, dir_ + "/a.textproto");
  EXPECT_EQ(store_->Find("b"), nullptr);
  // Compiled-in names are still there.
  EXPECT_NE(store_->Find("chain"), nullptr);
}

TEST_F(StrategyFilesTest, ReloadAfterAnEditTakesEffect) {
  Write("a.textproto", Variant("a", 7.0));
  std::unique_ptr<StrategyFiles> files = Open();
  std::weak_ptr<const StrategyDefinition> first = store_->Find("a");
  const uint64_t version = store_->version();

  // Nothing changed: nothing reloaded, the version stays.
  StrategyFiles::Report report = files->Reload();
  EXPECT_THAT(report.loaded, IsEmpty());
  EXPECT_FALSE(report.changed);
  EXPECT_EQ(store_->version(), version);

  Write("a.textproto", Variant("a", 5.5));
  report = files->Reload();
  EXPECT_THAT(report.loaded, ElementsAre("a"));
  EXPECT_THAT(report.errors, IsEmpty());
  EXPECT_GT(store_->version(), version);
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 5.5);
  // Nobody holds the first definition any more.
  EXPECT_TRUE(first.expired());
}

TEST_F(StrategyFilesTest, InvalidEditKeepsTheRunningDefinition) {
  Write("a.textproto", Variant("a", 7.0));
  std::unique_ptr<StrategyFiles> files = Open();
  std::shared_ptr<const StrategyDefinition> running = store_->Find("a");

  Write("a.textproto",
        "name: \"a\"\nparams {\n  goalie { max_guard_dist: 5 }\n  tackle { min_probability: 2 "
        "}\n}\n");
  StrategyFiles::Report report = files->Reload();
  EXPECT_THAT(report.loaded, IsEmpty());
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(report.errors[0].field, "params.tackle.min_probability");
  EXPECT_EQ(report.errors[0].line, 4);
  EXPECT_THAT(report.errors[0].ToString(), HasSubstr("a.textproto:4:"));
  EXPECT_EQ(store_->Find("a"), running);
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 7.0);

  // Still rejected (and reported) on the next reload, until fixed.
  report = files->Reload();
  EXPECT_EQ(report.errors.size(), 1u);
  Write("a.textproto", Variant("a", 6.0));
  report = files->Reload();
  EXPECT_THAT(report.errors, IsEmpty());
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 6.0);
}

TEST_F(StrategyFilesTest, DeletedFileRemovesItsNameAndUncoversTheCompiledIn) {
  Write("a.textproto", Variant("a", 7.0));
  Write("rules.textproto", Variant("rules", 4.0));
  std::unique_ptr<StrategyFiles> files = Open();
  EXPECT_EQ(store_->Find("rules")->config.goalie.max_guard_dist, 4.0);
  std::filesystem::remove(dir_ + "/a.textproto");
  std::filesystem::remove(dir_ + "/rules.textproto");
  StrategyFiles::Report report = files->Reload();
  EXPECT_THAT(report.removed, ::testing::UnorderedElementsAre("a", "rules"));
  EXPECT_EQ(store_->Find("a"), nullptr);
  EXPECT_EQ(store_->Find("rules")->source, "compiled-in");
}

TEST_F(StrategyFilesTest, DuplicateNamesRejectTheLaterFile) {
  Write("1.textproto", Variant("same", 7.0));
  Write("2.textproto", Variant("same", 3.0));
  std::unique_ptr<StrategyFiles> files = Open();
  ASSERT_EQ(files->initial_report().errors.size(), 1u);
  EXPECT_EQ(files->initial_report().errors[0].file, dir_ + "/2.textproto");
  EXPECT_THAT(files->initial_report().errors[0].reason, HasSubstr("already defined"));
  EXPECT_EQ(store_->Find("same")->config.goalie.max_guard_dist, 7.0);
}

TEST_F(StrategyFilesTest, WatcherPicksAChangeUp) {
  Write("a.textproto", Variant("a", 7.0));
  std::unique_ptr<StrategyFiles> files = Open(absl::Milliseconds(20));
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 7.0);
  Write("a.textproto", Variant("a", 3.0));
  Write("new.textproto", Variant("new", 2.0));
  // The watcher polls every 20 ms; give it up to 20 s on a loaded machine.
  for (int i = 0; i < 2000 && (store_->Find("new") == nullptr ||
                               store_->Find("a")->config.goalie.max_guard_dist != 3.0);
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(store_->Find("a")->config.goalie.max_guard_dist, 3.0);
  ASSERT_NE(store_->Find("new"), nullptr);
  EXPECT_GE(files->watch_reloads(), 1u);
}

}  // namespace
}  // namespace ss2d
