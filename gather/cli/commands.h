#pragma once
/// The command line: `thrifty render`, `thrifty check`, `thrifty compare`. Exit status: 0 success,
/// 1 internal failure, 2 bad input, 130 interrupted (see docs/robustness.md).
#include "gather/cli/options.h"

namespace thrifty::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;  ///< 128 + SIGINT, as a shell reports a Ctrl-C

/// Runs the command line and returns the exit status. Catches every exception ("thrifty: internal error: ...").
int run(int argc, char** argv);

/// `thrifty render`: parse, solve, gather, write the image and its statistics atomically.
int run_render(const RenderOptions& options);
/// `thrifty check`: parse, validate, print a summary and the settings in force to stdout.
int run_check(const RenderOptions& options);
/// `thrifty solve`: parse, solve, write the solution file atomically (and keep it in the cache folder, if any).
int run_solve(const RenderOptions& options);
/// `thrifty export`: the leaf mesh with its radiosity per vertex as .ply or .glb (from --solution, or solved).
int run_export(const RenderOptions& options);
/// `thrifty merge`: stitch the part files of `render --tile I/N` into one image and its statistics, atomically.
int run_merge(const MergeOptions& options);
/// `thrifty compare`: print RMSE and CIELAB Delta E of two images to stdout; optionally write a difference image.
int run_compare(const CompareOptions& options);

}  // namespace thrifty::cli
