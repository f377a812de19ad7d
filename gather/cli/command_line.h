#pragma once
/// The command line's one table: a CLI11 app whose subcommands declare every option of every command (its
/// spellings, the name of its value, its help, which commands take it) and hand each value, as it is read, to
/// the check that stores it in Options. options.cpp parses with it; usage.cpp prints the help from it.
/// Private to gather/cli: only options.cpp, usage.cpp and command_line.cpp include CLI11.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <CLI/CLI.hpp>

#include "gather/cli/options.h"

namespace thrifty::cli {

/// A refused option value, thrown by its check while CLI11 reads the words; what() is the whole message.
struct OptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The app of `thrifty` with one subcommand per command; every check stores into `into`, which must outlive it.
/// Its subcommands allow extra words, so that unknown options and surplus files reach parse_arguments, which
/// words their messages.
std::unique_ptr<CLI::App> make_command_line(Options& into);

/// "render", "check", ... ("" for Command::none).
const char* command_name(Command c);
/// The command a word names, if any.
std::optional<Command> command_from(std::string_view word);

/// A number written out in full ("2", "-0.5e1", ".5"), finite; nullopt otherwise ("inf", "2x", "").
std::optional<double> number_from(std::string_view text);

/// The spellings an option is shown with in the help ("-q, --quiet", "-o OUT"): hidden aliases are left out.
std::string option_display(const CLI::Option& option);

}  // namespace thrifty::cli
