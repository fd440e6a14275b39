// `ressort run SCENE --export-frames DIR`: one surface file per output frame, re-readable, and
// bad requests refused (exit 2) before anything is written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

namespace cli_test = ressort_cli_test;

class ExportFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ressort_export_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `ressort run ARGS` in the test directory; returns the exit code, stderr in err_.
  int run(const std::string& args) {
    // Built by appending: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
    std::string command = "cd ";
    command += cli_test::quote(dir_);
    command += " && ";
    command += cli_test::quote(cli_test::cli);
    command += " run ";
    command += args;
    command += " > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    std::ifstream in(dir_ / "err.txt");
    std::ostringstream text;
    text << in.rdbuf();
    err_ = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
  std::string err_;
};

/// Vertex lines of an OBJ file.
int vertex_lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind("v ", 0) == 0;
  return n;
}

TEST_F(ExportFrames, JellyDropWritesOneObjPerFrame) {
  // 0.1 s at 60 frames/s: frames 0 … 6.
  ASSERT_EQ(run(cli_test::quote(cli_test::scenes_dir / "jelly_drop.json") +
                " --duration 0.1 --export-frames csv/frames --out csv"),
            0)
      << err_;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "csv" / "frames")) {
    if (entry.path().filename() == ".ressort-output") continue;  // the set's manifest
    ++files;
    EXPECT_EQ(entry.path().extension(), ".obj");
    EXPECT_EQ(vertex_lines(entry.path()), 98) << entry.path();  // the cube's surface vertices
  }
  EXPECT_EQ(files, 7);
  EXPECT_TRUE(fs::exists(dir_ / "csv" / "frames" / "jelly_drop_000006.obj"));
}

TEST_F(ExportFrames, PlyAndGlbFormats) {
  for (const std::string format : {"ply", "glb"}) {
    ASSERT_EQ(run(cli_test::quote(cli_test::scenes_dir / "jelly_drop.json") +
                  " --duration 0.02 --export-frames csv/" + format + " --export-format " + format +
                  " --out csv"),
              0)
        << err_;
    EXPECT_TRUE(fs::exists(dir_ / "csv" / format / ("jelly_drop_000001." + format))) << format;
  }
}

TEST_F(ExportFrames, BadRequestsExit2AndWriteNothing) {
  EXPECT_EQ(run(cli_test::quote(cli_test::scenes_dir / "oscillator.json") +
                " --export-frames frames --out csv"),
            2);
  EXPECT_EQ(err_,
            "ressort: error: --export-frames: oscillator.json has no \"mesh\" section, so no "
            "surface to export\n");
  // Frames outside the output directory would be a second set, put in place apart.
  EXPECT_EQ(run(cli_test::quote(cli_test::scenes_dir / "jelly_drop.json") +
                " --export-frames frames --out csv"),
            2);
  EXPECT_EQ(err_,
            "ressort: error: --export-frames frames: is outside the output directory csv: put "
            "the frames inside it (e.g. --export-frames csv/frames), so that they and the CSVs "
            "appear together as one set\n");
  EXPECT_EQ(run(cli_test::quote(cli_test::scenes_dir / "jelly_drop.json") +
                " --export-frames csv/f --export-format fbx --out csv"),
            2);
  EXPECT_FALSE(fs::exists(dir_ / "csv"));
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  EXPECT_FALSE(fs::exists(dir_ / "f"));
}

}  // namespace
