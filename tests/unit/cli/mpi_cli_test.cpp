// `mpirun -n 2 thrifty render` through the built binary (issue 12, label mpi): the same bytes as one process for
// thrifty, brute, radiosity and path, whatever the tile size; the ranks' figures in the statistics; a failing rank
// stops the job with its message and exit status and nothing is written; bad input is reported once.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/unit/cli/run_thrifty.h"

namespace thrifty::cli {
namespace {

// mpirun as CI runs it: as root (allowed through Open MPI's variables), two ranks on however many cores.
Outcome mpirun(const test::TempDir& dir, int ranks, const std::string& args, const std::string& env = "") {
  return run_launched(dir,
                      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + env + " '" THRIFTY_MPIEXEC "' -n " +
                          std::to_string(ranks) + " --oversubscribe",
                      args);
}

std::string box_scene() {
  return "camera { location <0, 1, -0.9> look_at <0, 0.8, 0> fov 45 }\n"
         "settings { image { width 20 height 14 output \"box.pfm\" } gather { samples 24 }"
         " radiosity { error 0.02 shadow_rays 4 } threads 1 }\n"
         "variant \"radiosity\" { gather { method radiosity } }\n"
         "variant \"brute\" { gather { method brute } }\n"
         "variant \"path\" { gather { method path path_samples 4 } }\n"
         "box { <-1, 0, -1>, <1, 2, 1> material { diffuse 0.7 } double_sided }\n"
         "box { <-0.4, 0, -0.2>, <0.2, 0.6, 0.4> material { diffuse rgb <0.7, 0.3, 0.2> } }\n"
         "polygon { <-0.3, 1.99, -0.3>, <0.3, 1.99, -0.3>, <0.3, 1.99, 0.3>, <-0.3, 1.99, 0.3>"
         " material { emission 5 } }\n";
}

TEST(MpiCli, TwoRanksGiveTheBytesOfOneProcessForEveryMethod) {
  test::TempDir dir("mpi-equal");
  write(dir.file("s.scene"), box_scene());
  Outcome one = run(dir, "render s.scene --variant all -o one.pfm -q");
  ASSERT_EQ(one.status, 0) << one.err;
  for (int size : {5, 64}) {
    std::string out = "two-" + std::to_string(size);
    Outcome two = mpirun(dir, 2, "render s.scene --variant all -q --tile-size " + std::to_string(size) + " -o " + out + ".pfm");
    ASSERT_EQ(two.status, 0) << two.err;
    EXPECT_EQ(two.err, "");
    for (std::string v : {"", "-radiosity", "-brute", "-path"})
      EXPECT_EQ(read_all(dir.file(out + v + ".pfm")), read_all(dir.file("one" + v + ".pfm"))) << size << v;
  }
  const std::string stats = read_all(dir.file("two-5.stats.json"));
  EXPECT_NE(stats.find("\"mpi.ranks\": 2"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"mpi.tiles\": 12"), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"mpi.rank1.tiles\""), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"mpi.broadcast_bytes\""), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"time.mpi.rank1.busy\""), std::string::npos) << stats;
}

// A value of the statistics JSON, or -1 if the key is not there.
double stat(const std::string& json, const std::string& key) {
  std::size_t at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? -1.0 : std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

// The box at a size where many corners are shared by enough samples to earn the vertex pass and classification,
// so that every rank prepares and classifies a share (gather/final_gather/preparation_split.h).
std::string shared_box_scene() {
  std::string scene = box_scene();
  scene.replace(scene.find("width 20 height 14"), 18, "width 44 height 32");
  scene.replace(scene.find("samples 24 }"), 12, "samples 24 antialias 2 }");
  return scene + "variant \"link\" { gather { oracle link } }\n";
}

TEST(MpiCli, RanksShareThePreparationAndGiveTheBytesOfOneProcess) {
  test::TempDir dir("mpi-shared");
  write(dir.file("s.scene"), shared_box_scene());
  Outcome one = run(dir, "render s.scene --variant all -o one.pfm -q");
  ASSERT_EQ(one.status, 0) << one.err;
  for (int ranks : {2, 3}) {
    std::string out = "k" + std::to_string(ranks);
    Outcome k = mpirun(dir, ranks, "render s.scene --variant all -q --tile-size 9 -o " + out + ".pfm");
    ASSERT_EQ(k.status, 0) << k.err;
    for (std::string v : {"", "-link", "-brute", "-radiosity", "-path"})
      EXPECT_EQ(read_all(dir.file(out + v + ".pfm")), read_all(dir.file("one" + v + ".pfm"))) << ranks << v;
    for (std::string v : {"", "-link", "-brute"}) {
      const std::string stats = read_all(dir.file(out + v + ".stats.json"));
      const std::string alone = read_all(dir.file("one" + v + ".stats.json"));
      EXPECT_GT(stat(stats, "mpi.exchange_bytes"), 0.0) << stats;
      double listed = 0.0;
      for (int r = 0; r < ranks; ++r) {
        const std::string rank = "mpi.rank" + std::to_string(r);
        EXPECT_GT(stat(stats, rank + ".vertices_listed"), 0.0) << ranks << v << " " << rank;
        EXPECT_GE(stat(stats, "time." + rank + ".share"), 0.0) << ranks << v << " " << rank;
        if (v != "-brute") {
          EXPECT_GT(stat(stats, rank + ".vertices_prepared"), 0.0) << ranks << v << " " << rank;
          EXPECT_GT(stat(stats, rank + ".vertices_classified"), 0.0) << ranks << v << " " << rank;
        }
        listed += stat(stats, rank + ".vertices_listed");
      }
      // The shares cover the listed vertices once, and the job's counts are one process's (but the leaf links:
      // a triangle on a border between shares is pushed by both ranks).
      EXPECT_EQ(listed, stat(alone, "gather.vertices_listed")) << ranks << v;
      for (std::string key : {"gather.vertices_listed", "gather.vertices_prepared",
                              "gather.vertex_shadow_rays", "gather.fraction_vis_sampled", "gather.senders_per_vertex"})
        EXPECT_EQ(stat(stats, key), stat(alone, key)) << ranks << v << " " << key;
    }
  }
}

TEST(MpiCli, OneSummaryForTheWholeJob) {
  test::TempDir dir("mpi-summary");
  write(dir.file("s.scene"), box_scene());
  Outcome two = mpirun(dir, 2, "render s.scene -o two.pfm");
  ASSERT_EQ(two.status, 0) << two.err;
  std::size_t first = two.err.find("thrifty: wrote two.pfm (20 x 14, thrifty)");
  EXPECT_NE(first, std::string::npos) << two.err;
  EXPECT_EQ(two.err.find("thrifty: wrote", first + 1), std::string::npos) << two.err;
}

TEST(MpiCli, AFailingRankStopsTheJobAndNothingIsWritten) {
  test::TempDir dir("mpi-fail");
  write(dir.file("s.scene"), box_scene());
  write(dir.file("box.pfm"), "previous");
  Outcome r = mpirun(dir, 2, "render s.scene -q", "THRIFTY_TEST_FAIL_RANK=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("thrifty: rank 1: failing on request (THRIFTY_TEST_FAIL_RANK)\n"), std::string::npos) << r.err;
  EXPECT_EQ(read_all(dir.file("box.pfm")), "previous");
  EXPECT_FALSE(std::filesystem::exists(dir.file("box.stats.json")));
  EXPECT_FALSE(has_temporary(dir));
}

TEST(MpiCli, BadInputIsReportedOnceWithExitStatus2) {
  test::TempDir dir("mpi-bad");
  write(dir.file("s.scene"), box_scene() + "sphere { <0, 1, 0> }\n");
  Outcome r = mpirun(dir, 2, "render s.scene -q");
  EXPECT_EQ(r.status, 2);
  std::size_t first = r.err.find("error:");
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("error:", first + 1), std::string::npos) << r.err;
  Outcome tile = mpirun(dir, 2, "render s.scene --tile 0/2 -q");
  EXPECT_EQ(tile.status, 2);
}

}  // namespace
}  // namespace thrifty::cli
