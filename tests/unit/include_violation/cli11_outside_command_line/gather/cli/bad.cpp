// Breaks one rule: CLI11 outside gather/cli/command_line.h.
#include <CLI/CLI.hpp>
