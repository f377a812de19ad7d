// The table of the command line (declared in command_line.h): every option of every command, declared once to
// CLI11, with the check that stores its value.
#include "gather/cli/command_line.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "lang/parse.h"

namespace thrifty::cli {
namespace {

// One bit per command in Spec::commands.
constexpr unsigned bit(Command c) { return 1u << static_cast<unsigned>(c); }
constexpr unsigned kR = bit(Command::render), kS = bit(Command::solve), kE = bit(Command::export_mesh),
                   kC = bit(Command::check), kP = bit(Command::compare), kM = bit(Command::merge);
constexpr unsigned kScene = kR | kS | kE | kC;

/// One row of the table. An option taken by several commands with different help has one row per help text.
struct Spec {
  const char* name;   ///< the spelling shown in the help and in messages when typed so: "-o", "--threads"
  const char* alias;  ///< a second spelling, accepted but not shown ("--output"); "" if none
  const char* value;  ///< the name of the value in the help ("OUT"); nullptr for a flag
  unsigned commands;  ///< bit(Command) of each command that takes it
  const char* help;   ///< lines separated by '\n'
};

// clang-format off
constexpr Spec kOptions[] = {
  {"-o", "--output", "OUT", kR, "output image (.exr .hdr .pfm linear; .png .jpg with exposure and sRGB);\n"
                                "default: the setting image.output"},
  {"-o", "--output", "OUT.sol", kS, "the solution file; default: the setting image.output with extension .sol"},
  {"-o", "--output", "OUT", kE, ".ply (8-bit display colours: exposure and sRGB, as a PNG shows them) or .glb\n"
                                "(glTF 2.0 binary, COLOR_0 linear); default: image.output with extension .ply"},
  {"--variant", "", "NAME|all", kR, "render a variant of the scene (output gets -NAME before the extension),\n"
                                    "or the base and every variant in turn, then a comparison sheet\n"
                                    "(OUT-sheet.png, OUT-sheet.json)"},
  {"--variant", "", "NAME", kS | kE, "use a variant's radiosity settings and seed"},
  {"--variant", "", "NAME", kC, "show the settings of a variant"},
  {"--reference", "", "NAME", kR, "with --variant all: the render the others are compared with (a variant's\n"
                                  "name or base); default: the setting reference"},
  {"-D", "--define", "Name=value", kScene, "declare Name before the scene is read (value is an expression's text)"},
  {"-I", "--include", "DIR", kScene, "search DIR for included files"},
  {"--set", "", "key=value", kR, "override a setting after the variant (thrifty check lists them)"},
  {"--set", "", "key=value", kS | kE | kC, "override a setting, as thrifty render would"},
  {"--threads", "", "N", kR | kS | kE, "worker threads (0: every core)"},
  {"--seed", "", "N", kR | kS | kE, "seed of every random choice, in [0, 2^53]"},
  {"--mesh", "", nullptr, kR, "also write OUT-mesh.png, the leaf mesh over the radiosity image"},
  {"--samples-image", "", nullptr, kR, "also write OUT-samples.exr (red: visibility, green: form-factor samples / N)"},
  {"--camera", "", "NAME|all", kR, "render a named camera (output gets -NAME before the extension), or the\n"
                                   "unnamed camera and every named one, all from one solution"},
  {"--frames", "", "N", kR, "render N animation frames, OUT-0000.ext ...; the scene is read per frame\n"
                            "with clock from A to B; the radiosity is solved again only when it changes"},
  {"--clock", "", "A:B", kR, "clock of the first and the last frame (default 0:1)"},
  {"--frame-range", "", "A:B", kR, "with --frames: render only frames A to B (from 0), e.g. one chunk of a job array"},
  {"--solution", "", "FILE", kR, "render from a solution file (thrifty solve) instead of solving; refused if it\n"
                                 "was solved from other geometry, materials or radiosity settings"},
  {"--solution", "", "FILE", kE, "export a solution file's mesh (checked against the scene) instead of solving"},
  {"--cache", "", "DIR", kR, "keep solutions in DIR by their hash and reuse them (the setting radiosity.cache)"},
  {"--cache", "", "DIR", kS, "also keep the solution in DIR (or take it from there)"},
  {"--cache", "", "DIR", kE, "take the solution from DIR if it is there (and keep it there)"},
  {"--tile", "", "I/N", kR, "render only tile I of N (bands of rows, I from 0) into OUT.tile-I-of-N.part;\n"
                            "thrifty merge stitches the parts"},
  {"--tile-size", "", "S", kR, "under mpirun: the ranks render S x S tiles (default 64)"},
  {"--diff", "", "OUT", kP, "write |A - B| * S to OUT (not A or B)"},
  {"--scale", "", "S", kP, "scale of the difference image (default 1, at most 1e30)"},
  {"-q", "--quiet", nullptr, kR | kS | kE, "print only errors and warnings"},
  {"-h", "--help", nullptr, kScene | kP | kM, "print this help"},
};

struct CommandSpec {
  Command command;
  const char* summary;  ///< one line in the general help
  const char* footer;   ///< what the command writes or prints, after its options
};

constexpr CommandSpec kCommands[] = {
  {Command::render, "render an image", "writes OUT and OUT.stats.json (OUT without its extension), each atomically"},
  {Command::solve, "solve the radiosity and write the solution file",
   "writes OUT.sol atomically: the hierarchy, the links and the leaf mesh with its radiosity, and the hashes of\n"
   "the geometry, materials and radiosity settings it was solved from; thrifty render --solution reads it;\n"
   "then OUT.sol.stats.json (solve, save, file size)"},
  {Command::export_mesh, "the leaf mesh with its radiosity",
   "writes the conforming leaf mesh (no T-vertices) with the radiance at each vertex, atomically: .ply with\n"
   "8-bit display values and the float linear radiance, .glb with linear COLOR_0; then OUT.stats.json (OUT the\n"
   "whole file name); any glTF viewer or MeshLab shows it"},
  {Command::check, "parse, validate, print a summary and the settings in force",
   "prints counts of objects, triangles, emitters, materials and variants, the cameras, and every setting\n"
   "with its value ('*' marks a value changed from the default)"},
  {Command::compare, "RMSE and CIELAB Delta E between two images",
   "prints the RMSE of the radiance and the mean, 99th percentile and largest CIELAB Delta E\n"
   "(linear sRGB, exposure 1, D65); .png and .jpg are read through the inverse sRGB curve"},
  {Command::merge, "stitch the part files of render --tile into one image",
   "stitches the part files written by thrifty render --tile I/N into OUT (any image format) and\n"
   "OUT.stats.json, atomically; refuses parts of another scene, other settings or another split, and names\n"
   "the missing tiles"},
};
// clang-format on

std::optional<long long> integer_from(std::string_view text) {
  long long v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& text) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return std::nullopt;
  return std::make_pair(text.substr(0, eq), text.substr(eq + 1));
}

/// A:B or I/N: two parts around `separator`, each read by `read`.
template <typename Read>
auto pair_from(const std::string& value, char separator, Read read) {
  std::size_t at = value.find(separator);
  using Part = decltype(read(value));
  if (at == std::string::npos) return std::pair<Part, Part>{};
  return std::pair<Part, Part>{read(value.substr(0, at)), read(value.substr(at + 1))};
}

std::string range_error(const std::string& option, const char* range, const std::string& value) {
  return "option '" + option + "' expects an integer in " + range + ", got '" + value + "'";
}

// The options whose own check words what an empty value means; every other option refuses one.
bool checks_empty_itself(std::string_view name) { return name == "-D" || name == "--set" || name == "--cache"; }

std::string store_render_number(std::string_view name, const std::string& value, RenderOptions& r) {
  auto v = integer_from(value);
  if (name == "--threads") {
    if (!v || *v < 0 || *v > 4096) return range_error("--threads", "[0, 4096]", value);
    r.threads = static_cast<int>(*v);
  } else if (name == "--seed") {
    // The same range as the setting `seed`, whose values are exact in double precision.
    if (!v || *v < 0 || *v > (1LL << 53)) return range_error("--seed", "[0, 2^53]", value);
    r.seed = static_cast<std::uint64_t>(*v);
  } else if (name == "--frames") {
    if (!v || *v < 1 || *v > 100000) return range_error("--frames", "[1, 100000]", value);
    r.frames = static_cast<int>(*v);
  } else if (name == "--tile-size") {
    if (!v || *v < 1 || *v > 16384) return range_error("--tile-size", "[1, 16384]", value);
    r.tile_size = static_cast<int>(*v);
  }
  return "";
}

std::string store_render_pair(std::string_view name, const std::string& value, RenderOptions& r) {
  if (name == "--clock") {
    auto [a, b] = pair_from(value, ':', number_from);
    if (!a || !b) return "option '--clock' expects A:B, two numbers, got '" + value + "'";
    r.clock_from = *a, r.clock_to = *b, r.clock_given = true;
  } else if (name == "--frame-range") {
    auto [a, b] = pair_from(value, ':', integer_from);
    if (!a || !b || *a < 0 || *b < *a || *b >= 100000)
      return "option '--frame-range' expects A:B, frame numbers with 0 <= A <= B, got '" + value + "'";
    r.frame_first = static_cast<int>(*a), r.frame_last = static_cast<int>(*b);
  } else if (name == "--tile") {
    auto [i, count] = pair_from(value, '/', integer_from);
    if (!i || !count || *count < 1 || *count > 16384 || *i < 0 || *i >= *count)
      return "option '--tile' expects I/N with 0 <= I < N <= 16384 (tile I of N, from 0), got '" + value + "'";
    r.tile_index = static_cast<int>(*i), r.tile_count = static_cast<int>(*count);
  }
  return "";
}

// Checks and stores one option's value; returns the error, or "". `spelled` is the spelling on the command line.
std::string store(std::string_view name, const std::string& spelled, const std::string& value, Options& o) {
  RenderOptions& r = o.render;
  if (value.empty() && !checks_empty_itself(name)) return "option '" + spelled + "' has an empty value";
  if (name == "-o") return (r.output = value), "";
  if (name == "--variant") return (r.variant = value), "";
  if (name == "--reference") return (r.reference = value), "";
  if (name == "-I") return r.include_dirs.push_back(value), "";
  if (name == "--camera") return (r.camera = value), "";
  if (name == "--solution") return (r.solution = value), "";
  if (name == "--diff") return (o.compare.diff = value), "";
  if (name == "--cache") return value.empty() ? "option '--cache' needs a folder" : ((r.cache = value), "");
  if (name == "-D") {
    auto kv = split_assignment(value);
    if (!kv) return "option '" + spelled + "' expects Name=value, got '" + value + "'";
    if (auto why = lang::declared_name_error(kv->first)) return "option '" + spelled + "' " + value + ": " + *why;
    return r.defines.push_back(*kv), "";
  }
  if (name == "--set") {
    auto kv = split_assignment(value);
    if (!kv) return "option '--set' expects key=value, got '" + value + "'";
    return r.sets.push_back(*kv), "";
  }
  if (name == "--scale") {
    auto v = number_from(value);
    // A difference of at most 1 per channel times the scale must stay finite in single precision.
    if (!v || *v <= 0 || *v > 1e30) return "option '--scale' expects a number in (0, 1e30], got '" + value + "'";
    return (o.compare.scale = *v), "";
  }
  if (name == "--clock" || name == "--frame-range" || name == "--tile") return store_render_pair(name, value, r);
  return store_render_number(name, value, r);
}

void store_flag(std::string_view name, Options& o) {
  if (name == "-q") o.render.quiet = true;
  if (name == "--mesh") o.render.mesh = true;
  if (name == "--samples-image") o.render.samples_image = true;
  if (name == "-h") o.help = true;
}

// Declares one spelling of a value option; a hidden one goes to the group "", which the help leaves out.
void add_value_option(CLI::App& app, const Spec& spec, const std::string& spelling, bool hidden, Options& o) {
  std::string name = spec.name;
  CLI::Option* option = app.add_option_function<std::string>(
      spelling,
      [name, spelling, &o](const std::string& value) {
        std::string error = store(name, spelling, value, o);
        if (!error.empty()) throw OptionError(error);
      },
      spec.help);
  // Checked as each word is read, so the first mistake on the line is the one reported, and repeated options
  // (-D, -I, --set) keep their order.
  option->type_name(spec.value)->trigger_on_parse();
  if (hidden) option->group("");
}

void add_options(CLI::App& app, Command c, Options& o) {
  for (const Spec& spec : kOptions) {
    if (!(spec.commands & bit(c))) continue;
    std::string alias = spec.alias;
    if (!spec.value) {
      std::string name = spec.name;
      app.add_flag_callback(alias.empty() ? name : name + "," + alias, [name, &o] { store_flag(name, o); },
                            spec.help);
      continue;
    }
    add_value_option(app, spec, spec.name, false, o);
    if (!alias.empty()) add_value_option(app, spec, alias, true, o);
  }
}

void add_positionals(CLI::App& app, Command c, Options& o) {
  if (c == Command::compare) {
    app.add_option("a", o.compare.a)->type_name("A");
    app.add_option("b", o.compare.b)->type_name("B");
  } else if (c == Command::merge) {
    app.add_option("out", o.merge.output)->type_name("OUT");
    app.add_option("parts", o.merge.parts)->type_name("PART...");
  } else {
    app.add_option("scene", o.render.scene_file)->type_name("FILE.scene");
  }
}

}  // namespace

std::optional<double> number_from(std::string_view text) {
  if (text.empty() || std::string_view("+-.0123456789").find(text[0]) == std::string_view::npos) return std::nullopt;
  std::string s(text);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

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
  for (const CommandSpec& spec : kCommands)
    if (word == command_name(spec.command)) return spec.command;
  return std::nullopt;
}

std::unique_ptr<CLI::App> make_command_line(Options& into) {
  auto app = std::make_unique<CLI::App>("thrifty: hierarchical radiosity and a thrifty final gather", "thrifty");
  app->set_help_flag();  // the help is ours (usage.cpp), and "help COMMAND" too
  app->allow_extras();
  app->require_subcommand(0, 1);  // a word naming another command later on is a file name, not a second command
  for (const CommandSpec& spec : kCommands) {
    CLI::App* sub = app->add_subcommand(command_name(spec.command), spec.summary);
    sub->allow_extras();
    sub->footer(spec.footer);
    add_positionals(*sub, spec.command, into);
    add_options(*sub, spec.command, into);
  }
  return app;
}

std::string option_display(const CLI::Option& option) {
  if (option.get_positional()) return option.get_type_name();
  std::string out;
  for (const std::string& s : option.get_snames()) out += (out.empty() ? "-" : ", -") + s;
  for (const std::string& l : option.get_lnames()) out += (out.empty() ? "--" : ", --") + l;
  if (option.get_items_expected_max() > 0) out += " " + option.get_type_name();
  return out;
}

}  // namespace thrifty::cli
