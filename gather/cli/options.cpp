// parse_arguments: CLI11 reads the words against the table of command_line.cpp; this file is the thin layer
// around it that keeps the documented conventions (docs/cli.md) and words every message as the tests expect.
#include "gather/cli/options.h"

#include <algorithm>
#include <cctype>

#include "gather/cli/command_line.h"

namespace thrifty::cli {
namespace {

std::string who(Command c) { return std::string("'thrifty ") + command_name(c) + "'"; }

/// The option a word names, if it is one of the command's (a positional name is not an option).
const CLI::Option* find_option(const CLI::App& command, const std::string& name) {
  const CLI::Option* option = command.get_option_no_throw(name);
  return option && !option->get_positional() ? option : nullptr;
}

bool is_flag(const CLI::Option* option) { return option && option->get_items_expected_max() == 0; }

/// The words after the command as CLI11 gets them, or the error of one. Before "--": "--name=value" and
/// "-X=value" become "--name" "value" and "-X" "value" (so an empty value stays a value, and "-o=out.png" means
/// out.png, not "=out.png"); a flag given a value and a last word that needs one are refused here, by their
/// spelling. "-Xvalue" is left to CLI11.
std::string normalise(const CLI::App& command, const std::vector<std::string>& words, std::vector<std::string>& out) {
  bool options_ended = false;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (options_ended || word.size() < 2 || word[0] != '-') {
      out.push_back(word);
      options_ended = options_ended || word == "--";
      continue;
    }
    if (word == "--") {
      options_ended = true;
      out.push_back(word);
      continue;
    }
    bool is_long = word[1] == '-';
    std::size_t eq = is_long ? word.find('=') : (word.size() > 2 && word[2] == '=' ? 2 : std::string::npos);
    std::string name = eq == std::string::npos ? word : word.substr(0, eq);
    const CLI::Option* option = find_option(command, name);
    if (eq != std::string::npos && is_flag(option)) return "option '" + name + "' takes no value";
    if (eq != std::string::npos && option) {
      out.push_back(name);
      out.push_back(word.substr(eq + 1));
      continue;
    }
    if (option && !is_flag(option) && i + 1 == words.size()) return "option '" + name + "' needs a value";
    out.push_back(word);
  }
  return "";
}

/// The first word CLI11 could not place: an unknown option, or a file too many.
std::string extra_word_error(Command c, const std::string& word, bool is_option) {
  if (is_option) return "unknown option '" + word + "' for " + who(c);
  if (c == Command::compare) return who(c) + " takes two images, got also '" + word + "'";
  return who(c) + " takes one scene file, got also '" + word + "'";
}

/// Runs CLI11 over the command's words; returns the first error, worded as docs/cli.md shows.
std::string read_command(Command c, const std::vector<std::string>& args, Options& o) {
  std::unique_ptr<CLI::App> app = make_command_line(o);
  CLI::App* command = app->get_subcommand(command_name(c));
  std::vector<std::string> words;
  if (std::string e = normalise(*command, {args.begin() + 1, args.end()}, words); !e.empty()) return e;
  std::size_t options_end = std::find(words.begin(), words.end(), "--") - words.begin();
  std::vector<std::string> reversed(words.rbegin(), words.rend());
  reversed.push_back(args[0]);
  try {
    app->parse(reversed);
  } catch (const OptionError& e) {
    return e.what();
  } catch (const CLI::ArgumentMismatch& e) {
    // A value missing after an option inside a cluster of short flags ("-qo"); CLI11 names the option first.
    std::string text = e.what();
    return "option '" + text.substr(0, text.find(':')) + "' needs a value";
  } catch (const CLI::ParseError& e) {
    return who(c) + ": " + e.what();
  }
  // After "--", CLI11 hands a file too many back to the top app once the command's files are full, and keeps
  // the "--" itself among the extra words if the command still wanted files when it came.
  std::vector<std::string> extras = command->remaining();
  for (const std::string& w : app->remaining()) extras.push_back(w);
  if (auto marker = std::find(extras.begin(), extras.end(), "--"); options_end < words.size() && marker != extras.end())
    extras.erase(marker);
  if (extras.empty()) return "";
  const std::string& first = extras.front();
  auto at = std::find(words.begin(), words.end(), first) - words.begin();
  bool is_option = first.size() > 1 && first[0] == '-' && static_cast<std::size_t>(at) < options_end;
  // An unknown "--name=value" is named without its value.
  std::string shown = is_option && first[1] == '-' ? first.substr(0, first.find('=')) : first;
  return extra_word_error(c, shown, is_option);
}

std::string missing_positional(Command c, const Options& o) {
  if (c == Command::compare && o.compare.b.empty()) return who(c) + " needs two images";
  if (c == Command::merge) return o.merge.parts.empty() ? who(c) + " needs an output image and at least one part" : "";
  if (c != Command::compare && o.render.scene_file.empty()) return who(c) + " needs a scene file";
  return "";
}

/// Options that cannot work together, each refused by name.
std::string combination_error(Command c, const RenderOptions& r) {
  if (!r.reference.empty() && r.variant != "all") return "option '--reference' needs '--variant all'";
  if (c == Command::solve && r.variant == "all")
    return "'thrifty solve' writes one solution: '--variant' takes a name, not 'all'";
  if (c == Command::export_mesh && r.variant == "all")
    return "'thrifty export' writes one mesh: '--variant' takes a name, not 'all'";
  if (r.camera == "all" && r.variant == "all")
    return "'--camera all' and '--variant all' exclude each other: the comparison sheet compares the variants "
           "of one camera";
  if (r.clock_given && r.frames == 0) return "option '--clock' needs '--frames'";
  if (r.frames > 0 && r.variant == "all")
    return "'--frames' and '--variant all' exclude each other: render the frames of one variant at a time";
  if (r.frame_last >= 0 && r.frames == 0) return "option '--frame-range' needs '--frames'";
  if (r.frame_last >= r.frames && r.frames > 0)
    return "option '--frame-range' " + std::to_string(r.frame_first) + ":" + std::to_string(r.frame_last) +
           " reaches past the last frame, " + std::to_string(r.frames - 1) + " (frames are numbered from 0)";
  if (r.tile_count > 0 && r.variant == "all")
    return "'--tile' and '--variant all' exclude each other: merge the tiles of one variant at a time";
  if (r.tile_count > 0 && (r.mesh || r.samples_image))
    return "'--tile' writes a part file only: '--mesh' and '--samples-image' need the whole image";
  if (!r.solution.empty() && !r.cache.empty()) return "options '--solution' and '--cache' exclude each other";
  return "";
}

// "help", "-h", "--help", alone or with one command.
ParsedArguments help_request(const std::vector<std::string>& args) {
  ParsedArguments out;
  out.options.help = true;
  if (args.size() > 2) return (out.error = "'" + args[0] + "' takes at most one command, got '" + args[2] + "'"), out;
  if (args.size() > 1) {
    std::optional<Command> topic = command_from(args[1]);
    if (!topic) return (out.error = "unknown command '" + args[1] + "'"), out;
    out.options.command = *topic;
  }
  return out;
}

}  // namespace

ParsedArguments parse_arguments(const std::vector<std::string>& args) {
  ParsedArguments out;
  Options& o = out.options;
  if (args.empty()) return (out.error = "no command given"), out;
  const std::string& first = args[0];
  if (first == "-h" || first == "--help" || first == "help") return help_request(args);
  if (first == "--version" || first == "-V") return (o.version = true), out;
  std::optional<Command> command = command_from(first);
  if (!command) {
    out.error = first[0] == '-' ? "unknown option '" + first + "'" : "unknown command '" + first + "'";
    return out;
  }
  o.command = *command;
  out.error = read_command(*command, args, o);
  if (out.ok() && !o.help) out.error = missing_positional(o.command, o);
  if (out.ok() && !o.help) out.error = combination_error(o.command, o.render);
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
