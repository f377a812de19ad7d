// The command line's entry point: parse the arguments, dispatch, and turn every exception into exit status 1.
#include "gather/cli/commands.h"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "gather/cli/scene_setup.h"

#ifndef THRIFTY_VERSION
#define THRIFTY_VERSION "unknown"
#endif

namespace thrifty::cli {
namespace {

int dispatch(const Options& options) {
  if (options.version) return std::printf("thrifty %s\n", THRIFTY_VERSION), kExitOk;
  if (options.help) return std::fputs(usage_text(options.command).c_str(), stdout), kExitOk;
  switch (options.command) {
    case Command::render: return run_render(options.render);
    case Command::check: return run_check(options.render);
    case Command::compare: return run_compare(options.compare);
    case Command::solve: return run_solve(options.render);
    case Command::export_mesh: return run_export(options.render);
    case Command::merge: return run_merge(options.merge);
    case Command::none: break;
  }
  return kExitBadInput;
}

}  // namespace

int run(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    ParsedArguments parsed = parse_arguments(args);
    if (!parsed.ok()) {
      print_error(parsed.error);
      std::fputs(usage_text(parsed.options.command).c_str(), stderr);
      return kExitBadInput;
    }
    return dispatch(parsed.options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thrifty: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "thrifty: internal error: unknown exception\n");
  }
  return kExitInternal;
}

}  // namespace thrifty::cli
