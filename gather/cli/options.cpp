#include "gather/cli/options.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "lang/parse.h"

namespace thrifty::cli {
namespace {

const char* command_name(Command c) {
  switch (c) {
    case Command::render: return "render";
    case Command::check: return "check";
    case Command::compare: return "compare";
    case Command::solve: return "solve";
    case Command::export_mesh: return "export";
    case Command::merge: return "merge";
    case Command::none: break;
  }
  return "";
}

std::optional<Command> command_from(std::string_view word) {
  if (word == "render") return Command::render;
  if (word == "check") return Command::check;
  if (word == "compare") return Command::compare;
  if (word == "solve") return Command::solve;
  if (word == "export") return Command::export_mesh;
  if (word == "merge") return Command::merge;
  return std::nullopt;
}

std::optional<long long> integer_from(std::string_view text) {
  long long v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<double> number_from(std::string_view text) {
  if (text.empty() || std::string_view("+-.0123456789").find(text[0]) == std::string_view::npos) return std::nullopt;
  std::string s(text);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Walks the words after the command, splitting "--opt=value" and "-Xvalue" and handing out values.
class ArgumentReader {
 public:
  ArgumentReader(const std::vector<std::string>& args, std::size_t first) : args_(args), next_(first) {}

  bool done() const { return next_ >= args_.size(); }
  /// The next word.
  std::string take() { return args_[next_++]; }
  /// The value of an option: inline, or the next word. nullopt if there is none.
  std::optional<std::string> value(std::optional<std::string>& inline_value) {
    if (inline_value) return std::exchange(inline_value, std::nullopt);
    if (done()) return std::nullopt;
    return take();
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t next_;
};

struct Word {
  std::string name;                  ///< "-o", "--threads", or the positional text
  std::optional<std::string> value;  ///< text after '=' or after a short option's letter
  bool positional = false;
};

Word split_word(const std::string& word, bool options_ended) {
  if (options_ended || word.size() < 2 || word[0] != '-') return {word, std::nullopt, true};
  if (word[1] == '-') {
    std::size_t eq = word.find('=');
    if (eq == std::string::npos) return {word, std::nullopt, false};
    return {word.substr(0, eq), word.substr(eq + 1), false};
  }
  if (word.size() > 2) return {word.substr(0, 2), word.substr(2), false};
  return {word, std::nullopt, false};
}

std::string needs_value(const std::string& option) { return "option '" + option + "' needs a value"; }

std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& text) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return std::nullopt;
  return std::make_pair(text.substr(0, eq), text.substr(eq + 1));
}

// One option of render / check; returns an error or "" when handled.
std::string render_option(const Word& w, std::string value, Options& o) {
  RenderOptions& r = o.render;
  const std::string& n = w.name;
  if (n == "-o" || n == "--output") {
    r.output = value;
  } else if (n == "--variant") {
    r.variant = value;
  } else if (n == "--reference") {
    r.reference = value;
  } else if (n == "-D" || n == "--define") {
    auto kv = split_assignment(value);
    if (!kv) return "option '" + n + "' expects Name=value, got '" + value + "'";
    if (auto why = lang::declared_name_error(kv->first)) return "option '" + n + "' " + value + ": " + *why;
    r.defines.push_back(*kv);
  } else if (n == "-I" || n == "--include") {
    r.include_dirs.push_back(value);
  } else if (n == "--set") {
    auto kv = split_assignment(value);
    if (!kv) return "option '--set' expects key=value, got '" + value + "'";
    r.sets.push_back(*kv);
  } else if (n == "--threads") {
    auto v = integer_from(value);
    if (!v || *v < 0 || *v > 4096) return "option '--threads' expects an integer in [0, 4096], got '" + value + "'";
    r.threads = static_cast<int>(*v);
  } else if (n == "--seed") {
    auto v = integer_from(value);
    // The same range as the setting `seed`, whose values are exact in double precision.
    if (!v || *v < 0 || *v > (1LL << 53)) return "option '--seed' expects an integer in [0, 2^53], got '" + value + "'";
    r.seed = static_cast<std::uint64_t>(*v);
  } else if (n == "--frames") {
    auto v = integer_from(value);
    if (!v || *v < 1 || *v > 100000) return "option '--frames' expects an integer in [1, 100000], got '" + value + "'";
    r.frames = static_cast<int>(*v);
  } else if (n == "--clock") {
    std::size_t colon = value.find(':');
    std::optional<double> a = colon == std::string::npos ? std::nullopt : number_from(value.substr(0, colon));
    std::optional<double> b = colon == std::string::npos ? std::nullopt : number_from(value.substr(colon + 1));
    if (!a || !b) return "option '--clock' expects A:B, two numbers, got '" + value + "'";
    r.clock_from = *a, r.clock_to = *b, r.clock_given = true;
  } else if (n == "--frame-range") {
    std::size_t colon = value.find(':');
    auto a = colon == std::string::npos ? std::nullopt : integer_from(value.substr(0, colon));
    auto b = colon == std::string::npos ? std::nullopt : integer_from(value.substr(colon + 1));
    if (!a || !b || *a < 0 || *b < *a || *b >= 100000)
      return "option '--frame-range' expects A:B, frame numbers with 0 <= A <= B, got '" + value + "'";
    r.frame_first = static_cast<int>(*a), r.frame_last = static_cast<int>(*b);
  } else if (n == "--tile") {
    std::size_t slash = value.find('/');
    auto i = slash == std::string::npos ? std::nullopt : integer_from(value.substr(0, slash));
    auto count = slash == std::string::npos ? std::nullopt : integer_from(value.substr(slash + 1));
    if (!i || !count || *count < 1 || *count > 16384 || *i < 0 || *i >= *count)
      return "option '--tile' expects I/N with 0 <= I < N <= 16384 (tile I of N, from 0), got '" + value + "'";
    r.tile_index = static_cast<int>(*i), r.tile_count = static_cast<int>(*count);
  } else if (n == "--tile-size") {
    auto v = integer_from(value);
    if (!v || *v < 1 || *v > 16384) return "option '--tile-size' expects an integer in [1, 16384], got '" + value + "'";
    r.tile_size = static_cast<int>(*v);
  } else if (n == "--camera") {
    r.camera = value;
  } else if (n == "--solution") {
    r.solution = value;
  } else if (n == "--cache") {
    if (value.empty()) return "option '--cache' needs a folder";
    r.cache = value;
  }
  return "";
}

bool render_takes_value(Command c, const std::string& n) {
  if (n == "-D" || n == "--define" || n == "-I" || n == "--include" || n == "--variant" || n == "--set") return true;
  if (c == Command::solve) return n == "-o" || n == "--output" || n == "--threads" || n == "--seed" || n == "--cache";
  if (c == Command::export_mesh)
    return n == "-o" || n == "--output" || n == "--threads" || n == "--seed" || n == "--cache" || n == "--solution";
  return c == Command::render &&
         (n == "-o" || n == "--output" || n == "--threads" || n == "--seed" || n == "--reference" ||
          n == "--solution" || n == "--cache" || n == "--camera" || n == "--frames" || n == "--clock" ||
          n == "--tile" || n == "--tile-size" || n == "--frame-range");
}

bool render_flag(Command c, const std::string& n, RenderOptions& r) {
  if ((c == Command::solve || c == Command::export_mesh) && (n == "-q" || n == "--quiet")) return r.quiet = true;
  if (c != Command::render) return false;
  if (n == "-q" || n == "--quiet") return r.quiet = true;
  if (n == "--mesh") return r.mesh = true;
  if (n == "--samples-image") return r.samples_image = true;
  return false;
}

std::string compare_option(const Word& w, const std::string& value, CompareOptions& c) {
  if (w.name == "--diff") {
    c.diff = value;
    return "";
  }
  auto v = number_from(value);
  // A difference of at most 1 per channel times the scale must stay finite in single precision.
  if (!v || *v <= 0 || *v > 1e30) return "option '--scale' expects a number in (0, 1e30], got '" + value + "'";
  c.scale = *v;
  return "";
}

std::string positional(Command c, const std::string& word, Options& o) {
  std::string who = std::string("'thrifty ") + command_name(c) + "'";
  if (c == Command::merge) {
    if (o.merge.output.empty()) return (o.merge.output = word), "";
    return o.merge.parts.push_back(word), "";
  }
  if (c == Command::compare) {
    if (o.compare.a.empty()) return (o.compare.a = word), "";
    if (o.compare.b.empty()) return (o.compare.b = word), "";
    return who + " takes two images, got also '" + word + "'";
  }
  if (o.render.scene_file.empty()) return (o.render.scene_file = word), "";
  return who + " takes one scene file, got also '" + word + "'";
}

std::string missing_positional(Command c, const Options& o) {
  std::string who = std::string("'thrifty ") + command_name(c) + "'";
  if (c == Command::compare && o.compare.b.empty()) return who + " needs two images";
  if (c == Command::merge) return o.merge.parts.empty() ? who + " needs an output image and at least one part" : "";
  if (c != Command::compare && o.render.scene_file.empty()) return who + " needs a scene file";
  return "";
}

// Reads one option word; returns an error or "".
std::string command_option(Command c, Word w, ArgumentReader& reader, Options& o) {
  if (w.name == "-h" || w.name == "--help") return (o.help = true), "";
  bool compare_value = c == Command::compare && (w.name == "--diff" || w.name == "--scale");
  bool takes_value = compare_value || (c != Command::compare && c != Command::merge && render_takes_value(c, w.name));
  if (!takes_value) {
    if (!w.value && render_flag(c, w.name, o.render)) return "";
    if (w.value && w.name.rfind("--", 0) == 0 && render_flag(c, w.name, o.render))
      return "option '" + w.name + "' takes no value";
    std::string shown = w.name.rfind("--", 0) == 0 || !w.value ? w.name : w.name + *w.value;
    return "unknown option '" + shown + "' for 'thrifty " + command_name(c) + "'";
  }
  std::optional<std::string> value = reader.value(w.value);
  if (!value) return needs_value(w.name);
  return compare_value ? compare_option(w, *value, o.compare) : render_option(w, *value, o);
}

}  // namespace

ParsedArguments parse_arguments(const std::vector<std::string>& args) {
  ParsedArguments out;
  Options& o = out.options;
  if (args.empty()) return (out.error = "no command given"), out;
  const std::string& first = args[0];
  if (first == "-h" || first == "--help" || first == "help") {
    o.help = true;
    if (args.size() > 2) return (out.error = "'" + first + "' takes at most one command, got '" + args[2] + "'"), out;
    if (args.size() > 1) {
      std::optional<Command> topic = command_from(args[1]);
      if (!topic) return (out.error = "unknown command '" + args[1] + "'"), out;
      o.command = *topic;
    }
    return out;
  }
  if (first == "--version" || first == "-V") return (o.version = true), out;
  std::optional<Command> command = command_from(first);
  if (!command) {
    out.error = first[0] == '-' ? "unknown option '" + first + "'" : "unknown command '" + first + "'";
    return out;
  }
  o.command = *command;
  ArgumentReader reader(args, 1);
  bool options_ended = false;
  while (!reader.done()) {
    std::string word = reader.take();
    if (word == "--" && !options_ended) {
      options_ended = true;
      continue;
    }
    Word w = split_word(word, options_ended);
    out.error = w.positional ? positional(o.command, w.name, o) : command_option(o.command, w, reader, o);
    if (!out.error.empty()) return out;
  }
  if (!o.help) out.error = missing_positional(o.command, o);
  if (out.ok() && !o.help && !o.render.reference.empty() && o.render.variant != "all")
    out.error = "option '--reference' needs '--variant all'";
  if (out.ok() && !o.help && o.command == Command::solve && o.render.variant == "all")
    out.error = "'thrifty solve' writes one solution: '--variant' takes a name, not 'all'";
  if (out.ok() && !o.help && o.command == Command::export_mesh && o.render.variant == "all")
    out.error = "'thrifty export' writes one mesh: '--variant' takes a name, not 'all'";
  if (out.ok() && !o.help && o.render.camera == "all" && o.render.variant == "all")
    out.error =
        "'--camera all' and '--variant all' exclude each other: the comparison sheet compares the variants "
        "of one camera";
  if (out.ok() && !o.help && o.render.clock_given && o.render.frames == 0)
    out.error = "option '--clock' needs '--frames'";
  if (out.ok() && !o.help && o.render.frames > 0 && o.render.variant == "all")
    out.error = "'--frames' and '--variant all' exclude each other: render the frames of one variant at a time";
  if (out.ok() && !o.help && o.render.frame_last >= 0 && o.render.frames == 0)
    out.error = "option '--frame-range' needs '--frames'";
  if (out.ok() && !o.help && o.render.frame_last >= o.render.frames && o.render.frames > 0)
    out.error = "option '--frame-range' " + std::to_string(o.render.frame_first) + ":" +
                std::to_string(o.render.frame_last) + " reaches past the last frame, " +
                std::to_string(o.render.frames - 1) + " (frames are numbered from 0)";
  if (out.ok() && !o.help && o.render.tile_count > 0 && o.render.variant == "all")
    out.error = "'--tile' and '--variant all' exclude each other: merge the tiles of one variant at a time";
  if (out.ok() && !o.help && o.render.tile_count > 0 && (o.render.mesh || o.render.samples_image))
    out.error = "'--tile' writes a part file only: '--mesh' and '--samples-image' need the whole image";
  if (out.ok() && !o.help && !o.render.solution.empty() && !o.render.cache.empty())
    out.error = "options '--solution' and '--cache' exclude each other";
  return out;
}

scene::SettingValue typed_setting_value(std::string_view text) {
  if (auto v = number_from(text)) return *v;
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "on" || lower == "true" || lower == "yes") return true;
  if (lower == "off" || lower == "false" || lower == "no") return false;
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
    return std::string(text.substr(1, text.size() - 2));
  return std::string(text);
}

}  // namespace thrifty::cli
