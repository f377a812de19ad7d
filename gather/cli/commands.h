#pragma once
/// The command line: `thrifty render`, `thrifty check`, `thrifty compare`. Exit status: 0 success,
/// 1 internal failure, 2 bad input (see docs/robustness.md).
namespace thrifty::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

/// Runs the command line and returns the exit status.
int run(int argc, char** argv);

}  // namespace thrifty::cli
