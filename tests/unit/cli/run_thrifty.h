#pragma once
// Running the built thrifty binary from a test: its exit status, stdout and stderr, and small file helpers.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/unit/temp_dir.h"

namespace thrifty::cli {

inline const std::string kThrifty = THRIFTY_BINARY_DIR "/thrifty";

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int status = -1;
  std::string out, err;
};

// Runs thrifty in `dir` with `args` (shell words) after `launcher` (shell words before the binary, such as an
// mpirun command, or empty), capturing stdout and stderr.
inline Outcome run_launched(const test::TempDir& dir, const std::string& launcher, const std::string& args) {
  std::string command =
      "cd '" + dir.path().string() + "' && " + launcher + " '" + kThrifty + "' " + args + " > .stdout 2> .stderr";
  int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_all(dir.file(".stdout"));
  r.err = read_all(dir.file(".stderr"));
  std::filesystem::remove(dir.file(".stdout"));
  std::filesystem::remove(dir.file(".stderr"));
  return r;
}

// Runs thrifty in `dir` with `args` (shell words), capturing stdout and stderr.
inline Outcome run(const test::TempDir& dir, const std::string& args) { return run_launched(dir, "", args); }

inline void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline bool has_temporary(const test::TempDir& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

}  // namespace thrifty::cli
