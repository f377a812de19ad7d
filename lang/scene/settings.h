#pragma once
/// Render settings, as written in a scene file's `settings { ... }` block, a `variant` block, or `--set key=value`.
/// Every setting has a dotted key ("gather.jnd"), a default and a one-line description in one table
/// (settings.cpp), which the parser, the command line, `thrifty check` and docs/scene-language.md all use.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "lang/scene/source_location.h"

namespace thrifty::scene {

enum class GatherMethod { thrifty, brute, radiosity, path };
enum class Oracle { vertex, link };

struct ImageSettings {
  int width = 512;
  int height = 384;
  std::string output = "out.exr";  ///< relative to the working directory of the run
  double exposure = 1.0;           ///< display value = exposure * radiance
};

struct RadiositySettings {
  double error = 1e-3;     ///< refinement threshold, relative to the brightest sender's power
  double min_area = 1e-4;  ///< smallest element area, in scene units squared
  int shadow_rays = 16;    ///< stratified visibility rays per link
  int iterations = 8;      ///< most refine / gather / push-pull rounds
  bool clustering = true;  ///< start from one self-link of the root cluster (off: link all input pairs)
  bool closure = true;     ///< carry the light the links miss at each leaf (docs/solver.md S6, the closure rule)
};

struct GatherSettings {
  GatherMethod method = GatherMethod::thrifty;
  int samples = 400;  ///< N: importance-weighted samples per point, shared among senders (paper 2.4)
  double jnd = 1.0;   ///< CIELAB Delta E threshold of the classification (paper 2.3)
  Oracle oracle = Oracle::vertex;
  int antialias = 1;          ///< n x n stratified samples per pixel
  int coherence = 0;          ///< image-space coherence block edge in pixels, thrifty and brute (0: off)
  int path_samples = 1024;    ///< samples per pixel for method path
  int path_depth = 256;       ///< longest path for method path (Russian roulette ends most far sooner)
};

struct Settings {
  ImageSettings image;
  RadiositySettings radiosity;
  GatherSettings gather;
  int threads = 0;          ///< 0: all cores
  std::uint64_t seed = 1;
  std::string reference;    ///< name of the variant the others are compared with (empty: none)
  std::string solution_cache;  ///< radiosity.cache: folder of solution files found by their hash (empty: none);
                               ///< relative to the working directory; not part of any solution's hash
};

/// A value written for a setting: a number, a boolean, or a word / string ("thrifty", "out.exr").
using SettingValue = std::variant<double, bool, std::string>;

/// One `key value` written in a settings or variant block, or on the command line.
struct SettingAssignment {
  std::string key;  ///< dotted: "image.width", "gather.jnd", "threads"
  SettingValue value;
  SourceLocation where;
};

/// A named set of overrides of the base settings: `variant "fast" { gather { jnd 3 } }`.
struct Variant {
  std::string name;
  std::vector<SettingAssignment> assignments;
  SourceLocation where;
};

/// One row of the settings table.
struct SettingInfo {
  std::string_view key;
  std::string_view kind;  ///< "integer", "number", "boolean", "string", or "a | b | c" for a choice
  std::string_view default_text;
  std::string_view description;
};

/// The whole table, in documentation order.
const std::vector<SettingInfo>& setting_table();

/// Sets one setting. Returns an error message (naming the key and what it expects) or nullopt on success.
std::optional<std::string> apply_setting(Settings& settings, std::string_view key, const SettingValue& value);

/// Base settings with a variant's overrides applied (the assignments were checked when parsed).
Settings resolve(const Settings& base, const Variant& variant);

/// The current value of a setting as text, as `thrifty check` prints it.
std::string setting_text(const Settings& settings, std::string_view key);

std::string_view to_string(GatherMethod m);
std::string_view to_string(Oracle o);

}  // namespace thrifty::scene
