#pragma once
/// The command line as data: a pure function from argv to Options, with the exact error and help texts, so
/// tests can check every case without running a command. CLI11 reads the words against the option table of
/// gather/cli/command_line.cpp; the help is printed from the same table (docs/cli.md, "Libraries").
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lang/scene/settings.h"

namespace thrifty::cli {

enum class Command { none, render, check, compare, solve, export_mesh, merge };

/// `thrifty render FILE.scene ...` (also check and solve, which use fewer of them)
struct RenderOptions {
  std::string scene_file;
  std::string output;                                         ///< -o; empty: settings image.output
  std::string variant;                                        ///< --variant NAME or "all"; empty: the base
  std::string reference;                                      ///< --reference NAME (with --variant all); empty: the setting
  std::vector<std::pair<std::string, std::string>> defines;   ///< -D Name=value
  std::vector<std::string> include_dirs;                      ///< -I DIR
  std::vector<std::pair<std::string, std::string>> sets;      ///< --set key=value, in order
  std::optional<int> threads;                                 ///< --threads N (0: every core)
  std::optional<std::uint64_t> seed;                          ///< --seed N
  bool quiet = false;
  bool mesh = false;                                          ///< also write OUT-mesh.png
  bool samples_image = false;                                 ///< also write OUT-samples.exr
  std::string solution;                                       ///< --solution FILE: render from it, do not solve
  std::string cache;                                          ///< --cache DIR (render, solve): the setting radiosity.cache
  std::string camera;                                         ///< --camera NAME or "all"; empty: the default camera
  int frames = 0;                                             ///< --frames N: an animation of N frames (0: one picture)
  double clock_from = 0.0, clock_to = 1.0;                    ///< --clock A:B, clock of the first and last frame
  bool clock_given = false;                                   ///< --clock was given (it needs --frames)
  int frame_first = 0, frame_last = -1;                      ///< --frame-range A:B: render only frames A to B (-1: all)
  int tile_index = 0, tile_count = 0;                         ///< --tile I/N: render only tile I of N (0: all)
  int tile_size = 64;                                         ///< --tile-size S: the tiles of an mpirun render
};

/// `thrifty merge OUT PART...`
struct MergeOptions {
  std::string output;
  std::vector<std::string> parts;
};

/// `thrifty compare A B ...`
struct CompareOptions {
  std::string a, b;
  std::string diff;      ///< --diff OUT; empty: none
  double scale = 1.0;    ///< --scale S: the difference image shows |a - b| * S
};

struct Options {
  Command command = Command::none;
  bool help = false;     ///< --help, alone or after a command
  bool version = false;  ///< --version
  RenderOptions render;  ///< render, check and solve (check uses scene_file, defines, include_dirs, variant, sets)
  CompareOptions compare;
  MergeOptions merge;
};

/// Options, or an error message (without the usage text, which the caller prints after it).
struct ParsedArguments {
  Options options;
  std::string error;

  bool ok() const { return error.empty(); }
};

/// Parses the arguments after the program name. Never throws, never prints.
ParsedArguments parse_arguments(const std::vector<std::string>& args);

/// Help for one command, or the general help for Command::none. Ends with a newline.
std::string usage_text(Command command);

/// The type a `--set key=value` text gets: a number if it reads as one, on/off/true/false/yes/no as a boolean,
/// else a string (double quotes around it are removed).
scene::SettingValue typed_setting_value(std::string_view text);

}  // namespace thrifty::cli
