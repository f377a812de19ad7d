// The help texts of the command line (declared in options.h), printed from the table of command_line.cpp, so
// that every option the parser takes is listed with the words it was declared with.
#include "gather/cli/command_line.h"
#include "gather/cli/options.h"

namespace thrifty::cli {
namespace {

constexpr std::size_t kHelpColumn = 23;  // where an option's help starts

/// "thrifty render FILE.scene [options]": the command, its files, and "[options]" if it has any.
std::string synopsis(const CLI::App& command) {
  std::string out = "thrifty " + command.get_name();
  for (const CLI::Option* option : command.get_options([](const CLI::Option* o) { return o->get_positional(); }))
    out += " " + option->get_type_name();
  return out + " [options]";
}

/// `text` with every line but the first indented to the help column.
std::string indented(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '\n' ? "\n" + std::string(kHelpColumn, ' ') : std::string(1, ch);
  return out;
}

std::string command_help(const CLI::App& command) {
  std::string out = "usage: " + synopsis(command) + "\n";
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_positional() || option->get_group().empty()) continue;  // files, hidden aliases
    std::string left = "  " + option_display(*option);
    left += left.size() < kHelpColumn - 1 ? std::string(kHelpColumn - left.size(), ' ') : "  ";
    out += left + indented(option->get_description()) + "\n";
  }
  return out + command.get_footer() + "\n";
}

std::string general_help(const CLI::App& app) {
  std::string out;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    std::string line = (out.empty() ? "usage: " : "       ") + synopsis(*command);
    line += line.size() < 54 ? std::string(54 - line.size(), ' ') : "  ";
    out += line + command->get_description() + "\n";
  }
  return out +
         "       thrifty --help | --version | COMMAND --help | help COMMAND\n"
         "exit status: 0 success, 1 internal failure, 2 bad input, 130 interrupted\n";
}

}  // namespace

std::string usage_text(Command command) {
  Options unused;
  std::unique_ptr<CLI::App> app = make_command_line(unused);
  if (command == Command::none) return general_help(*app);
  return command_help(*app->get_subcommand(command_name(command)));
}

}  // namespace thrifty::cli
