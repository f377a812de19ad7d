#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gather/cli/atomic_file.h"
#include "tests/unit/temp_dir.h"

namespace thrifty::cli {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t file_count(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) n += entry.exists() ? 1 : 0;
  return n;
}

TEST(AtomicFile, TemporaryNameKeepsFolderAndExtension) {
  // The temporary file sits in the target's folder, hidden, with the same extension.
  std::string t = temporary_path_for("renders/out.exr");
  EXPECT_EQ(t.rfind("renders/.out.tmp-", 0), 0u) << t;
  EXPECT_EQ(t.substr(t.size() - 4), ".exr");
}

TEST(AtomicFile, TextReplacesTheOldFile) {
  // A second write replaces the content and leaves only the target behind.
  test::TempDir dir("atomic-text");
  std::string path = dir.file("a.json");
  ASSERT_FALSE(write_text_atomically(path, "first"));
  ASSERT_FALSE(write_text_atomically(path, "second"));
  EXPECT_EQ(read_all(path), "second");
  EXPECT_EQ(file_count(dir.path()), 1u);
}

TEST(AtomicFile, FailedWriteKeepsThePreviousFile) {
  // A writer that fails after creating its temporary leaves the old file intact and no temporary.
  test::TempDir dir("atomic-fail");
  std::string path = dir.file("out.png");
  ASSERT_FALSE(write_text_atomically(path, "previous"));
  std::optional<std::string> error = write_atomically(path, [](const std::string& temporary) {
    std::ofstream(temporary) << "half";
    return std::optional<std::string>("disk full");
  });
  ASSERT_TRUE(error);
  EXPECT_EQ(*error, "disk full");
  EXPECT_EQ(read_all(path), "previous");
  EXPECT_EQ(file_count(dir.path()), 1u);
}

TEST(AtomicFile, ImageOverAFolderFails) {
  // Renaming over a folder fails: the folder stays and no temporary remains.
  test::TempDir dir("atomic-folder");
  std::filesystem::create_directory(dir.file("out.exr"));
  std::optional<std::string> error = write_image_atomically(dir.file("out.exr"), gather::Image(2, 2), 1.0);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("out.exr"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("out.exr")));
  EXPECT_EQ(file_count(dir.path()), 1u);
}

TEST(AtomicFile, UnknownExtensionLeavesNothing) {
  // An unknown extension is refused before any file is made, and the message lists the known ones.
  test::TempDir dir("atomic-ext");
  std::string path = dir.file("out.tif");
  ASSERT_FALSE(write_text_atomically(path, "previous"));
  std::optional<std::string> error = write_image_atomically(path, gather::Image(2, 2), 1.0);
  ASSERT_TRUE(error);
  EXPECT_EQ(*error, "cannot write '" + path + "': unknown image format; known: .exr .hdr .pfm .png .jpg");
  EXPECT_EQ(read_all(path), "previous");
  EXPECT_EQ(file_count(dir.path()), 1u);
}

TEST(AtomicFile, CheckOutputPath) {
  // Paths are checked up front: format, folder existence, not a folder.
  test::TempDir dir("atomic-check");
  EXPECT_FALSE(check_output_path(dir.file("a.exr"), true));
  EXPECT_FALSE(check_output_path("relative.png", true));
  EXPECT_EQ(*check_output_path("a.bmp", true), "unknown image format for 'a.bmp'; known: .exr .hdr .pfm .png .jpg");
  EXPECT_FALSE(check_output_path(dir.file("a.json"), false));
  std::string missing = dir.file("no/a.exr");
  EXPECT_EQ(*check_output_path(missing, true),
            "cannot write '" + missing + "': folder '" + dir.file("no") + "' does not exist");
  EXPECT_EQ(*check_output_path(dir.path().string(), false), "cannot write '" + dir.path().string() + "': it is a folder");
}

TEST(AtomicFile, ImageWrittenAndReplaced) {
  // A good image write replaces a previous image with the same name, leaving one file.
  test::TempDir dir("atomic-image");
  std::string path = dir.file("out.exr");
  ASSERT_FALSE(write_image_atomically(path, gather::Image(2, 2, glm::vec3(1.0f)), 1.0));
  ASSERT_FALSE(write_image_atomically(path, gather::Image(3, 1, glm::vec3(0.5f)), 1.0));
  EXPECT_EQ(file_count(dir.path()), 1u);
  EXPECT_GT(std::filesystem::file_size(path), 0u);
}

TEST(AtomicFile, StagedFilesAreReplacedTogetherOrNotAtAll) {
  // An image and its statistics: a failure staging the second, or giving up before commit (Ctrl-C), replaces
  // neither and leaves no temporary; commit replaces both.
  test::TempDir dir("atomic-staged");
  std::string image = dir.file("out.png"), stats = dir.file("out.stats.json");
  ASSERT_FALSE(write_text_atomically(image, "old image"));
  ASSERT_FALSE(write_text_atomically(stats, "old stats"));
  {
    StagedFiles files;
    ASSERT_FALSE(files.add_text(image, "new image"));
    EXPECT_EQ(files.add(stats, [](const std::string&) { return std::optional<std::string>("disk full"); }),
              "disk full");
    EXPECT_FALSE(files.commit());
  }
  {
    StagedFiles files;
    ASSERT_FALSE(files.add_text(image, "new image"));
    ASSERT_FALSE(files.add_text(stats, "new stats"));
  }  // destroyed uncommitted
  EXPECT_EQ(read_all(image), "old image");
  EXPECT_EQ(read_all(stats), "old stats");
  EXPECT_EQ(file_count(dir.path()), 2u);
  StagedFiles files;
  ASSERT_FALSE(files.add_text(image, "new image"));
  ASSERT_FALSE(files.add_text(stats, "new stats"));
  ASSERT_FALSE(files.commit());
  EXPECT_EQ(read_all(image), "new image");
  EXPECT_EQ(read_all(stats), "new stats");
  EXPECT_EQ(file_count(dir.path()), 2u);
}

TEST(AtomicFile, OnlyTemporariesOfDeadProcessesAreRemoved) {
  // A temporary named after a process that no longer exists is stale; one of a live process (ours, pid 1) is not.
  test::TempDir dir("atomic-stale");
  pid_t dead = 4000000;
  while (::kill(dead, 0) == 0 || errno != ESRCH) ++dead;
  std::ofstream(dir.file(".out.tmp-" + std::to_string(dead) + ".png")) << "stale";
  std::ofstream(dir.file(".out.tmp-1.png")) << "live";
  std::ofstream(dir.file(".other.tmp-" + std::to_string(dead) + ".png")) << "another target's";
  EXPECT_EQ(remove_stale_temporaries(dir.file("out.png")), 1);
  EXPECT_EQ(file_count(dir.path()), 2u);
}

}  // namespace
}  // namespace thrifty::cli
