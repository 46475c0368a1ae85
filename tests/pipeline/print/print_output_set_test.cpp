// SPDX-License-Identifier: GPL-2.0-or-later
// Atomic outputs: commit renames, no commit leaves nothing, failures keep the previous outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "pdf_inspect.h"
#include "pipeline/print/output_set.h"
#include "tests/support/shared_data.h"

namespace ae::print {
namespace {

namespace fs = std::filesystem;

void put(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

TEST(PrintOutputSet, StagedPathsAreHiddenTempsInTheFolder) {
  ae::test::TempDir dir;
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok()) << set.error().message();
  const fs::path a = set->stage("sheet.pdf");
  const fs::path b = set->stage("report.json");
  EXPECT_EQ(a.parent_path(), dir.path());
  const std::string prefix = ".sheet.pdf.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(a.filename().string().rfind(prefix, 0), 0U) << a;
  EXPECT_NE(a, b);
  EXPECT_EQ(set->stage("sheet.pdf"), a);  // same name, same path
  EXPECT_EQ(set->final_path("sheet.pdf"), dir / "sheet.pdf");
}

TEST(PrintOutputSet, CommitRenamesEveryStagedFile) {
  ae::test::TempDir dir;
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  put(set->stage("sheet.pdf"), "pdf");
  ASSERT_TRUE(write_file_atomically(set->stage("report.json"), "{}").ok());
  EXPECT_EQ(names_in(dir.path()).count("sheet.pdf"), 0U);  // not visible before commit
  ASSERT_TRUE(set->commit().ok());
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{kOutputManifest, "report.json", "sheet.pdf"}));
  EXPECT_EQ(test::read_bytes(dir / "sheet.pdf"), "pdf");
  EXPECT_EQ(test::read_bytes(dir / kOutputManifest), "sheet.pdf\nreport.json\n");
  EXPECT_EQ(test::read_bytes(dir / "report.json"), "{}");
}

TEST(PrintOutputSet, CommitReplacesPreviousOutputs) {
  ae::test::TempDir dir;
  put(dir / "sheet.pdf", "old");
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  put(set->stage("sheet.pdf"), "new");
  ASSERT_TRUE(set->commit().ok());
  EXPECT_EQ(test::read_bytes(dir / "sheet.pdf"), "new");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{kOutputManifest, "sheet.pdf"}));  // no backup left
}

TEST(PrintOutputSet, CommitReplacesTheWholeSetAndLeavesOtherFilesAlone) {
  // A rerun with other layer names used to leave the old mask-*.png beside the new set.
  ae::test::TempDir dir;
  put(dir / "notes.txt", "mine");
  {
    auto set = OutputSet::open(dir.path());
    ASSERT_TRUE(set.ok());
    for (const char* name : {"print.png", "mask-bones.png", "mask-skin.png"}) put(set->stage(name), "first");
    ASSERT_TRUE(set->commit().ok());
  }
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  for (const char* name : {"print.png", "mask-organs.png"}) put(set->stage(name), "second");
  ASSERT_TRUE(set->commit().ok());
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{kOutputManifest, "mask-organs.png", "notes.txt", "print.png"}));
  EXPECT_EQ(test::read_bytes(dir / "notes.txt"), "mine");
}

TEST(PrintOutputSet, AHostileManifestRemovesNothingOutsideTheSet) {
  ae::test::TempDir dir;
  fs::create_directories(dir / "sub");
  put(dir / "sub" / "keep.png", "x");
  put(dir / "keep.png", "x");
  fs::create_symlink(dir / "keep.png", dir / "link.png");
  put(dir / kOutputManifest, "../keep.png\nsub/keep.png\n/etc/passwd\nsub\nlink.png\n..\n");
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  put(set->stage("print.png"), "new");
  ASSERT_TRUE(set->commit().ok());
  EXPECT_TRUE(fs::exists(dir / "sub" / "keep.png"));
  EXPECT_TRUE(fs::exists(dir / "keep.png"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));  // only regular files of the set are removed
  EXPECT_EQ(test::read_bytes(dir / kOutputManifest), "print.png\n");
}

TEST(PrintOutputSet, TasksForWriteEachEntryToItsStagedFile) {
  ae::test::TempDir dir;
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  const std::string page = "page";
  const std::vector<OutputWriter<std::string>> writers = {
      {"a.txt", [](const std::string& p, const fs::path& file) { return write_file_atomically(file, p + "-a"); }},
      {"b.txt", [](const std::string&, const fs::path&) -> Status { return fail("disk full"); }},
  };
  auto tasks = set->tasks_for(writers, page);
  ASSERT_EQ(tasks.size(), 2U);
  EXPECT_TRUE(tasks[0]().ok());
  const Status failed = tasks[1]();
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().message(), "failed to write b.txt: disk full");
  EXPECT_EQ(set->names(), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(test::read_bytes(set->stage("a.txt")), "page-a");
}

TEST(PrintOutputSet, DestructionWithoutCommitLeavesNothing) {
  ae::test::TempDir dir;
  {
    auto set = OutputSet::open(dir.path());
    ASSERT_TRUE(set.ok());
    put(set->stage("sheet.pdf"), "half");
    put(set->stage("preview.png"), "half");
    EXPECT_EQ(names_in(dir.path()).size(), 2U);
  }
  EXPECT_TRUE(names_in(dir.path()).empty());
}

TEST(PrintOutputSet, FailureMidwayKeepsOldFiles) {
  ae::test::TempDir dir;
  put(dir / "sheet.pdf", "old pdf");
  put(dir / "report.json", "old report");
  {
    auto set = OutputSet::open(dir.path());
    ASSERT_TRUE(set.ok());
    put(set->stage("sheet.pdf"), "new pdf");
    // ... the run fails here, before the report is written: the function returns an error.
  }
  EXPECT_EQ(test::read_bytes(dir / "sheet.pdf"), "old pdf");
  EXPECT_EQ(test::read_bytes(dir / "report.json"), "old report");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"report.json", "sheet.pdf"}));
}

TEST(PrintOutputSet, CommitRefusesAStagedFileThatWasNeverWritten) {
  ae::test::TempDir dir;
  put(dir / "sheet.pdf", "old pdf");
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  put(set->stage("sheet.pdf"), "new pdf");
  (void)set->stage("report.json");  // never written
  auto st = set->commit();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("failed to commit \"report.json\""), std::string::npos) << st.error().message();
  EXPECT_NE(st.error().message().find("was never written"), std::string::npos);
  EXPECT_EQ(test::read_bytes(dir / "sheet.pdf"), "old pdf");  // nothing renamed
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"sheet.pdf"}));
}

TEST(PrintOutputSet, ARenameFailureRollsBackTheFilesAlreadyRenamed) {
  ae::test::TempDir dir;
  put(dir / "a.pdf", "old a");
  fs::create_directories(dir / "b.json" / "occupied");  // rename(file, non-empty folder) fails
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  put(set->stage("new.png"), "new file");
  put(set->stage("a.pdf"), "new a");
  put(set->stage("b.json"), "new b");
  auto st = set->commit();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("failed to rename"), std::string::npos) << st.error().message();
  EXPECT_EQ(test::read_bytes(dir / "a.pdf"), "old a");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"a.pdf", "b.json"}));  // new.png rolled back too
}

TEST(PrintOutputSet, RejectsNamesThatAreNotPlainFileNames) {
  ae::test::TempDir dir;
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  const fs::path p = set->stage("sub/sheet.pdf");
  EXPECT_EQ(p.parent_path(), dir.path());  // never outside the folder
  put(p, "x");
  auto st = set->commit();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("not a plain file name"), std::string::npos);
  EXPECT_TRUE(names_in(dir.path()).empty());
}

TEST(PrintOutputSet, OpenCreatesTheFolderAndRemovesStaleTempsOfDeadRuns) {
  ae::test::TempDir dir;
  const fs::path out = dir / "out" / "run1";
  // A pid that cannot be alive (above the kernel's pid_max of 2^22).
  fs::create_directories(out);
  put(out / ".sheet.pdf.tmp-99999999-3", "stale");
  put(out / ".sheet.pdf.bak-99999999-4", "stale");
  put(out / (".mine.tmp-" + std::to_string(::getpid()) + "-1"), "live");  // this process: kept
  put(out / ".notes.tmp-abc", "not ours");
  put(out / "sheet.pdf", "output");
  auto set = OutputSet::open(out);
  ASSERT_TRUE(set.ok());
  EXPECT_EQ(names_in(out), (std::set<std::string>{".mine.tmp-" + std::to_string(::getpid()) + "-1",
                                                   ".notes.tmp-abc", "sheet.pdf"}));
  auto fresh = OutputSet::open(dir / "new" / "deep");
  ASSERT_TRUE(fresh.ok());
  EXPECT_TRUE(fs::is_directory(dir / "new" / "deep"));
}

TEST(PrintOutputSet, OpenFailsOnAFile) {
  ae::test::TempDir dir;
  put(dir / "file", "x");
  auto set = OutputSet::open(dir / "file");
  ASSERT_FALSE(set.ok());
  EXPECT_NE(set.error().message().find("failed to"), std::string::npos);
}

TEST(PrintOutputSet, MovedSetOwnsTheStagedFiles) {
  ae::test::TempDir dir;
  auto opened = OutputSet::open(dir.path());
  ASSERT_TRUE(opened.ok());
  OutputSet set = std::move(opened).value();
  put(set.stage("a.txt"), "a");
  OutputSet moved = std::move(set);
  ASSERT_TRUE(moved.commit().ok());
  EXPECT_EQ(test::read_bytes(dir / "a.txt"), "a");
}

TEST(PrintOutputSet, StagedFilesWrittenUnsyncedAreCommittedWithTheManifest) {
  ae::test::TempDir dir;
  auto set = OutputSet::open(dir.path());
  ASSERT_TRUE(set.ok());
  const std::string big(3 << 20, 'x');  // more than one write-back chunk
  ASSERT_TRUE(write_staged_file(set->stage("print.pdf"), big).ok());
  ASSERT_TRUE(write_staged_file(set->stage("empty.json"), "").ok());
  ASSERT_TRUE(set->commit().ok());
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{kOutputManifest, "empty.json", "print.pdf"}));  // no temp left
  EXPECT_EQ(test::read_bytes(dir / "print.pdf"), big);
  EXPECT_EQ(test::read_bytes(dir / "empty.json"), "");
  EXPECT_EQ(test::read_bytes(dir / kOutputManifest), "print.pdf\nempty.json\n");
}

TEST(PrintWriteStagedFile, NeverWritesThroughAnExistingFileOrLink) {
  ae::test::TempDir dir;
  put(dir / "target", "keep");
  fs::create_symlink(dir / "target", dir / "link");
  for (const char* name : {"target", "link"}) {
    const Status st = write_staged_file(dir / name, "new");
    ASSERT_FALSE(st.ok()) << name;
    EXPECT_NE(st.error().message().find("failed to create " + (dir / name).string()), std::string::npos)
        << st.error().message();
  }
  EXPECT_EQ(test::read_bytes(dir / "target"), "keep");
  fs::create_directories(dir / "folder");
  EXPECT_FALSE(write_staged_file(dir / "folder", "x").ok());
  EXPECT_FALSE(write_staged_file(dir / "missing" / "x.png", "x").ok());
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(PrintWriteFileAtomically, WritesAndReplaces) {
  ae::test::TempDir dir;
  ASSERT_TRUE(write_file_atomically(dir / "report.json", "{\"a\": 1}").ok());
  EXPECT_EQ(test::read_bytes(dir / "report.json"), "{\"a\": 1}");
  ASSERT_TRUE(write_file_atomically(dir / "report.json", "").ok());
  EXPECT_EQ(test::read_bytes(dir / "report.json"), "");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"report.json"}));
}

TEST(PrintWriteFileAtomically, FailureKeepsTheOldFileAndLeavesNoTemp) {
  ae::test::TempDir dir;
  fs::create_directories(dir / "report.json" / "occupied");
  auto st = write_file_atomically(dir / "report.json", "new");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("failed to write"), std::string::npos) << st.error().message();
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"report.json"}));
  EXPECT_FALSE(write_file_atomically(dir / "missing" / "x.json", "x").ok());
}

}  // namespace
}  // namespace ae::print
