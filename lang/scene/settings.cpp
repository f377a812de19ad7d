#include "lang/scene/settings.h"

#include <cmath>
#include <functional>
#include <limits>

namespace thrifty::scene {
namespace {

using Setter = std::function<std::optional<std::string>(Settings&, const SettingValue&)>;
using Getter = std::function<std::string(const Settings&)>;

struct Entry {
  SettingInfo info;
  Setter set;
  Getter get;
};

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::optional<double> as_number(const SettingValue& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  return std::nullopt;
}

std::string expects(std::string_view key, std::string_view what) {
  return "setting '" + std::string(key) + "' expects " + std::string(what);
}

Entry integer(std::string_view key, std::string_view def, std::string_view doc,
              std::function<int&(Settings&)> field, int lo, int hi) {
  std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {{key, "integer", def, doc},
          [=](Settings& s, const SettingValue& v) -> std::optional<std::string> {
            auto d = as_number(v);
            if (!d || !std::isfinite(*d) || *d != std::floor(*d) || *d < lo || *d > hi) return expects(key, range);
            field(s) = static_cast<int>(*d);
            return std::nullopt;
          },
          [=](const Settings& s) { return std::to_string(field(const_cast<Settings&>(s))); }};
}

Entry number(std::string_view key, std::string_view def, std::string_view doc, std::function<double&(Settings&)> field,
             double lo, double hi, bool open_low) {
  std::string range = std::string("a number in ") + (open_low ? "(" : "[") + number_text(lo) + ", " +
                      number_text(hi) + "]";
  return {{key, "number", def, doc},
          [=](Settings& s, const SettingValue& v) -> std::optional<std::string> {
            auto d = as_number(v);
            if (!d || !std::isfinite(*d) || *d < lo || *d > hi || (open_low && *d == lo)) return expects(key, range);
            field(s) = *d;
            return std::nullopt;
          },
          [=](const Settings& s) { return number_text(field(const_cast<Settings&>(s))); }};
}

Entry boolean(std::string_view key, std::string_view def, std::string_view doc, std::function<bool&(Settings&)> field) {
  return {{key, "boolean", def, doc},
          [=](Settings& s, const SettingValue& v) -> std::optional<std::string> {
            const bool* b = std::get_if<bool>(&v);
            if (!b) return expects(key, "a boolean (on, off, true, false, yes, no)");
            field(s) = *b;
            return std::nullopt;
          },
          [=](const Settings& s) { return std::string(field(const_cast<Settings&>(s)) ? "on" : "off"); }};
}

Entry text(std::string_view key, std::string_view def, std::string_view doc,
           std::function<std::string&(Settings&)> field) {
  return {{key, "string", def, doc},
          [=](Settings& s, const SettingValue& v) -> std::optional<std::string> {
            const std::string* t = std::get_if<std::string>(&v);
            if (!t) return expects(key, "a string");
            field(s) = *t;
            return std::nullopt;
          },
          [=](const Settings& s) { return "\"" + field(const_cast<Settings&>(s)) + "\""; }};
}

template <class Enum>
Entry choice(std::string_view key, std::string_view kinds, std::string_view def, std::string_view doc,
             std::function<Enum&(Settings&)> field, std::vector<Enum> values) {
  return {{key, kinds, def, doc},
          [=](Settings& s, const SettingValue& v) -> std::optional<std::string> {
            const std::string* t = std::get_if<std::string>(&v);
            if (t)
              for (Enum e : values)
                if (to_string(e) == *t) {
                  field(s) = e;
                  return std::nullopt;
                }
            return expects(key, "one of " + std::string(kinds));
          },
          [=](const Settings& s) { return std::string(to_string(field(const_cast<Settings&>(s)))); }};
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      integer("image.width", "512", "image width in pixels", [](Settings& s) -> int& { return s.image.width; },
              1, 16384),
      integer("image.height", "384", "image height in pixels",
              [](Settings& s) -> int& { return s.image.height; }, 1, 16384),
      text("image.output", "\"out.exr\"", "output image; .exr .hdr .pfm linear, .png .jpg with exposure and sRGB",
           [](Settings& s) -> std::string& { return s.image.output; }),
      number("image.exposure", "1", "display value = exposure * radiance (also the oracle's white)",
             [](Settings& s) -> double& { return s.image.exposure; }, 0, 1e12, true),
      number("radiosity.error", "0.001", "refinement threshold relative to the brightest sender's power",
             [](Settings& s) -> double& { return s.radiosity.error; }, 0, 1, true),
      number("radiosity.min_area", "0.0001", "smallest element area (scene units squared)",
             [](Settings& s) -> double& { return s.radiosity.min_area; }, 0, 1e30, true),
      integer("radiosity.shadow_rays", "16", "stratified visibility rays per link",
              [](Settings& s) -> int& { return s.radiosity.shadow_rays; }, 1, 256),
      integer("radiosity.iterations", "8", "most refine / gather / push-pull rounds",
              [](Settings& s) -> int& { return s.radiosity.iterations; }, 1, 1000),
      boolean("radiosity.clustering", "on", "cluster hierarchy over the input (off: link every input pair)",
              [](Settings& s) -> bool& { return s.radiosity.clustering; }),
      boolean("radiosity.closure", "on", "each leaf takes the light its links miss, measured by rays (off: links only)",
              [](Settings& s) -> bool& { return s.radiosity.closure; }),
      text("radiosity.cache", "\"\"", "folder of solution files found by their hash (empty: solve every run)",
           [](Settings& s) -> std::string& { return s.solution_cache; }),
      choice<GatherMethod>("gather.method", "thrifty | brute | radiosity | path", "thrifty",
                           "how the image is computed from the radiosity solution",
                           [](Settings& s) -> GatherMethod& { return s.gather.method; },
                           {GatherMethod::thrifty, GatherMethod::brute, GatherMethod::radiosity, GatherMethod::path}),
      integer("gather.samples", "400", "N: importance-weighted samples per point, shared among senders",
              [](Settings& s) -> int& { return s.gather.samples; }, 1, 1000000),
      number("gather.jnd", "1", "CIELAB Delta E below which a sender's variation is interpolated",
             [](Settings& s) -> double& { return s.gather.jnd; }, 0, 1000, false),
      choice<Oracle>("gather.oracle", "vertex | link", "vertex", "how sender variation is estimated",
                     [](Settings& s) -> Oracle& { return s.gather.oracle; }, {Oracle::vertex, Oracle::link}),
      integer("gather.antialias", "1", "n x n stratified samples per pixel",
              [](Settings& s) -> int& { return s.gather.antialias; }, 1, 64),
      integer("gather.coherence", "0",
              "block edge in pixels: the final gather is interpolated inside coherent blocks (0: off)",
              [](Settings& s) -> int& { return s.gather.coherence; }, 0, 256),
      integer("gather.path_samples", "1024", "samples per pixel for method path",
              [](Settings& s) -> int& { return s.gather.path_samples; }, 1, 10000000),
      integer("gather.path_depth", "256", "longest path for method path",
              [](Settings& s) -> int& { return s.gather.path_depth; }, 1, 1000),
      integer("threads", "0", "worker threads; 0 uses every core", [](Settings& s) -> int& { return s.threads; },
              0, 4096),
      {{"seed", "integer", "1", "seed of every random choice; same seed, same image"},
       [](Settings& s, const SettingValue& v) -> std::optional<std::string> {
         auto d = as_number(v);
         if (!d || *d != std::floor(*d) || *d < 0 || *d > 9007199254740992.0)
           return expects("seed", "a non-negative integer");
         s.seed = static_cast<std::uint64_t>(*d);
         return std::nullopt;
       },
       [](const Settings& s) { return std::to_string(s.seed); }},
      text("reference", "\"\"", "name of the variant the others are compared with",
           [](Settings& s) -> std::string& { return s.reference; }),
  };
  return table;
}

}  // namespace

const std::vector<SettingInfo>& setting_table() {
  static const std::vector<SettingInfo> infos = [] {
    std::vector<SettingInfo> out;
    for (const Entry& e : entries()) out.push_back(e.info);
    return out;
  }();
  return infos;
}

std::optional<std::string> apply_setting(Settings& settings, std::string_view key, const SettingValue& value) {
  for (const Entry& e : entries())
    if (e.info.key == key) return e.set(settings, value);
  return "unknown setting '" + std::string(key) + "'";
}

Settings resolve(const Settings& base, const Variant& variant) {
  Settings s = base;
  for (const SettingAssignment& a : variant.assignments) apply_setting(s, a.key, a.value);
  return s;
}

std::string setting_text(const Settings& settings, std::string_view key) {
  for (const Entry& e : entries())
    if (e.info.key == key) return e.get(settings);
  return {};
}

std::string_view to_string(GatherMethod m) {
  switch (m) {
    case GatherMethod::thrifty: return "thrifty";
    case GatherMethod::brute: return "brute";
    case GatherMethod::radiosity: return "radiosity";
    case GatherMethod::path: return "path";
  }
  return "thrifty";
}

std::string_view to_string(Oracle o) { return o == Oracle::vertex ? "vertex" : "link"; }

}  // namespace thrifty::scene
