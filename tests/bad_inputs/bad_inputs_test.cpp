// The catalogue of bad inputs (issue 17): each row of catalogue.txt runs `ressort <command>` on
// one file of files/ and must exit with the row's code and print the row's message on stderr,
// exactly one line; large inputs (a million digits, 50,000 nesting levels) are written here at
// run time instead of being committed. A crash or a sanitizer report fails the row: its exit
// code is not the expected one, and every row also bounds the time the command may take.
#include <chrono>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

const fs::path bad_inputs = RESSORT_BAD_INPUTS_DIR;

/// One row: `ressort <command with {} replaced by the input's path>` must exit with `exit_code`
/// and print `message` (which "{}" in it replaced by the input's file name) on stderr.
struct Row {
  std::string file;     ///< the input, in files/ or written by the test
  std::string command;  ///< e.g. "info {}" or "run {} --out out"
  int exit_code = 2;
  std::string message;  ///< expected stderr, without its final newline
};

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(' ');
  const auto end = text.find_last_not_of(' ');
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

/// catalogue.txt: "file | command | exit code | message" per line, '#' lines are comments.
std::vector<Row> catalogue() {
  std::vector<Row> rows;
  std::ifstream in(bad_inputs / "catalogue.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line, '|');
    if (f.size() < 4) {
      ADD_FAILURE() << "catalogue.txt: malformed row: " << line;
      continue;
    }
    std::string message = f[3];
    for (std::size_t k = 4; k < f.size(); ++k) message += "|" + f[k];  // '|' inside the message
    rows.push_back({trim(f[0]), trim(f[1]), std::stoi(trim(f[2])), trim(message)});
  }
  return rows;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

class BadInput : public RunCommand {
 protected:
  /// Runs the row on `path` and checks its exit code, its message and its duration.
  void expect_row(const Row& row, const fs::path& path) {
    const std::string command = replace_all(row.command, "{}", quote(path.string()));
    const auto start = std::chrono::steady_clock::now();
    const Result r = ressort(command);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, row.exit_code) << row.file << ": " << r.err;
    const std::string message = replace_all(row.message, "{dir}", (bad_inputs / "files").string());
    EXPECT_EQ(r.err, message + "\n") << row.file;
    EXPECT_TRUE(r.out.empty()) << r.out;
    // Refused inputs are refused at once: generous for the sanitizer build (about 10x slower).
    EXPECT_LT(seconds, 60.0) << row.file;
  }
};

TEST_F(BadInput, EveryCatalogueRowGivesItsMessageAndExitCode) {
  const std::vector<Row> rows = catalogue();
  ASSERT_GE(rows.size(), 40u);
  for (const Row& row : rows) {
    SCOPED_TRACE(row.file);
    expect_row(row, bad_inputs / "files" / row.file);
  }
}

/// The parts appended in order (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string).
std::string cat(std::initializer_list<std::string> parts) {
  std::string out;
  for (const std::string& part : parts) out.append(part);
  return out;
}

/// `text` written to work()/name, for the inputs too large to commit.
fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST_F(BadInput, ObjWithAMillionDigitCoordinate) {
  const fs::path obj =
      write(logs(), "digits.obj",
            cat({"v 0 0 0\nv 0.", std::string(1000000, '1'), " 0 0\nv 0 1 0\nf 1 2 3\n"}));
  expect_row({"digits.obj", "info {}", 2,
              "ressort: error: digits.obj:2: line is 1000008 bytes long, more than the 65536 "
              "allowed (split it: one vertex or face per line)"},
             obj);
}

TEST_F(BadInput, ObjWithAMillionTrailingSpaces) {
  const fs::path obj =
      write(logs(), "spaces.obj",
            cat({"v 0 0 0\nv 1 0 0\nv 0 1 0", std::string(1000000, ' '), "\nf 1 2 3\n"}));
  expect_row({"spaces.obj", "info {}", 2,
              "ressort: error: spaces.obj:3: line is 1000007 bytes long, more than the 65536 "
              "allowed (split it: one vertex or face per line)"},
             obj);
}

/// An OBJ triangle's three vertices and one face of `corners` corners (1 2 3 1 2 3 ...).
std::string obj_with_face(int corners) {
  std::string face = "f";
  for (int k = 0; k < corners; ++k) face.append(" ").append(std::to_string(k % 3 + 1));
  return cat({"v 0 0 0\nv 1 0 0\nv 0 1 0\n", face, "\n"});
}

TEST_F(BadInput, ObjWithA500000CornerFace) {
  expect_row({"corners.obj", "info {}", 2,
              "ressort: error: corners.obj:4: line is 1000001 bytes long, more than the 65536 "
              "allowed (split it: one vertex or face per line)"},
             write(logs(), "corners.obj", obj_with_face(500000)));
}

TEST_F(BadInput, ObjWithA5000CornerFaceOnAShortLine) {
  expect_row({"corners.obj", "info {}", 2,
              "ressort: error: corners.obj:4: face has 5000 corners, more than the 4096 allowed "
              "(split the polygon into smaller ones)"},
             write(logs(), "corners.obj", obj_with_face(5000)));
}

TEST_F(BadInput, ObjWithALongNumberIsQuotedInPart) {
  // A 100 KB number is refused by the line limit (above); a 72-character one on a short line by
  // the number limit, quoted in part.
  const fs::path obj =
      write(logs(), "long_number.obj",
            cat({"v 0 0 0\nv 1.", std::string(70, '5'), " 0 0\nv 0 1 0\nf 1 2 3\n"}));
  expect_row({"long_number.obj", "info {}", 2,
              "ressort: error: long_number.obj:2: a number is 72 characters long: "
              "'1.555555555555555555555555555555... (72 characters)' (a number has at most 64 "
              "characters)"},
             obj);
}

TEST_F(BadInput, SceneNested50000Levels) {
  const std::string deep = std::string(50000, '[') + std::string(50000, ']');
  const fs::path scene = write(logs(), "deep.json", cat({"{\"integrator\": ", deep, "}\n"}));
  expect_row({"deep.json", "info {}", 2,
              "ressort: error: deep.json:1:79: arrays and objects nested deeper than 64 levels "
              "(a scene nests at most a few levels; check the generator)"},
             scene);
}

TEST_F(BadInput, SetOverrideNested50000Levels) {
  const std::string deep = std::string(50000, '[') + std::string(50000, ']');
  const Result r = ressort("run " + quote(oscillator) + " --set " + quote("/dt=" + deep));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 500u);
}

TEST_F(BadInput, InfoOnADirectoryNamesIt) {
  fs::create_directories(work() / "some_dir");
  expect_row({"some_dir/", "info some_dir/", 2,
              "ressort: error: some_dir: is a directory, not a mesh file (give the path of a mesh "
              "file)"},
             work() / "some_dir");
}

TEST_F(BadInput, MeshBeyondTheMemoryLimitIsRefusedWithTheAmount) {
  const Result r = shell("RESSORT_MEMORY_LIMIT=1M " + quote(cli.string()) + " info " +
                         quote((bad_inputs / "../../meshes/models/cloth_tri_64x64.obj").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "ressort: error: cloth_tri_64x64.obj: would need about 24 MiB for reading it, more "
            "than the memory limit of 1 MiB (make the input smaller, or raise the limit with "
            "RESSORT_MEMORY_LIMIT, e.g. 8G)\n");
}

TEST_F(BadInput, LatticeBeyondTheMemoryLimitIsRefusedWithTheAmount) {
  // jelly_drop.json's 5-cell lattice at 128 cells: 129^3 nodes at 2 KiB, about 4.4 GB.
  const Result r = shell("RESSORT_MEMORY_LIMIT=1G " + quote(cli.string()) + " run " +
                         quote((scenes_dir / "jelly_drop.json").string()) +
                         " --set /mesh/lattice_resolution=128 --out out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "ressort: error: jelly_drop.json: /mesh/file: jelly_cube.obj: would need about 4193 "
            "MiB for a lattice of 128 x 128 x 128 cells, more than the memory limit of 1024 MiB "
            "(make the input smaller, or raise the limit with RESSORT_MEMORY_LIMIT, e.g. 8G)\n");
  EXPECT_TRUE(work_is_empty());
}

// An allocation that fails once the memory-limit check has passed (the limit raised past what
// the machine gives: here an address-space limit set by ulimit -v) is reported as out of memory
// wherever it happens: a std::vector's (the new handler) or Eigen's (a std::bad_alloc thrown
// through the commands' own handlers, which used to call it "cannot read it"). The limits
// sweep where the 64-cell lattice of jelly_cube.obj (about 700 MB) runs out, so the failing
// allocation falls in different places; each run ends in the message or in success.
TEST_F(BadInput, AnAllocationFailureIsReportedAsOutOfMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v stops it";
#else
  const std::string mesh = (bad_inputs / "../../meshes/models/jelly_cube.obj").string();
  int failures = 0;
  for (const int megabytes : {150, 300, 450, 600}) {
    const Result r =
        shell("ulimit -v " + std::to_string(megabytes * 1024) + "; RESSORT_MEMORY_LIMIT=64G " +
              quote(cli.string()) + " info " + quote(mesh) + " --body jelly --resolution 64");
    if (r.exit_code == 0) continue;
    ++failures;
    EXPECT_EQ(r.exit_code, 1) << megabytes << " MB: " << r.err;
    EXPECT_EQ(r.err,
              "ressort: error: out of memory (the input needs more memory than this machine can "
              "give: use a smaller mesh, lattice or scene)\n")
        << megabytes << " MB";
  }
  EXPECT_GT(failures, 0) << "no limit was low enough to make an allocation fail";
#endif
}

TEST_F(BadInput, SceneWithA100KilobyteKeyIsQuotedInPart) {
  const std::string key(100000, 'k');
  const fs::path scene = write(logs(), "key.json", cat({"{\"", key, "\": 1}\n"}));
  const Result r = ressort("info " + quote(scene.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
  EXPECT_EQ(r.err.rfind("ressort: error: key.json: /kkkk", 0), 0u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("... (100001 characters): unknown key"), std::string::npos)
      << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 1000u);
}

TEST_F(BadInput, SceneWithA100KilobyteStringIsQuotedInPart) {
  const fs::path scene =
      write(logs(), "string.json", cat({"{\"integrator\": \"", std::string(100000, 'x'), "\"}\n"}));
  const Result r = ressort("info " + quote(scene.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("... (100002 characters)"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 1000u);
}

}  // namespace
