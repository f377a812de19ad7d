#pragma once
/// A scene file parsed, flattened and solved at its own radiosity settings: the start of the tests that check whole
/// scenes (light_is_right_test, far_emitter_test).
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "lang/parse.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::test {

struct SolvedFile {
  scene::Scene scene;
  solver::InputGeometry geometry;
  solver::Solution solution;
};

/// `path` relative to the source tree, solved with `seed` (default: the scene's own); a parse error fails the
/// calling test.
inline SolvedFile solve_file(const std::string& path, std::optional<std::uint64_t> seed = {}) {
  lang::ParseResult parsed = lang::parse_file(std::string(THRIFTY_SOURCE_DIR) + "/" + path);
  EXPECT_TRUE(parsed.ok()) << parsed.diagnostics.format_all();
  scene::Diagnostics diagnostics;
  solver::InputGeometry g = solver::build_input_geometry(parsed.scene, diagnostics);
  scene::Statistics stats;
  solver::Solution sol = solver::solve(g, parsed.scene.settings.radiosity, seed.value_or(parsed.scene.settings.seed), stats, scene::silent_progress());
  return SolvedFile{std::move(parsed.scene), std::move(g), std::move(sol)};
}

}  // namespace thrifty::test
