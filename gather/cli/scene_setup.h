#pragma once
/// What render and check share: reading the scene with -D and -I, printing its diagnostics, picking variants and
/// resolving the settings in force (base, then the variant, then each --set, then --seed and --threads).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gather/cli/console_progress.h"
#include "gather/cli/options.h"
#include "lang/parse.h"
#include "lang/scene/scene.h"

namespace thrifty::cli {

/// Parses options.scene_file inside a "parse" progress phase and prints every diagnostic to stderr. Returns
/// nullopt if there were errors (already printed) or the parse was interrupted (progress.cancelled(), nothing
/// printed). `seconds` gets the parse time. `frame_clock`: the identifier clock of an animation frame.
std::optional<lang::ParseResult> load_scene(const RenderOptions& options, ConsoleProgress& progress,
                                            double& seconds, std::optional<double> frame_clock = {});

/// The variants to render for --variant: none ("" selects the base only, returned as a single nullptr), one, or
/// the base and all ("all"). On an unknown name, returns nullopt and sets `error`, listing the names.
std::optional<std::vector<const scene::Variant*>> select_variants(const scene::Scene& scene,
                                                                   const std::string& selection, std::string& error);

/// The cameras to render for --camera: "" the default (returned as a single nullptr), a named camera, or "all":
/// the unnamed camera (nullptr, if the scene has one) and every named one in file order. On an unknown name,
/// returns nullopt and sets `error`, listing the names.
std::optional<std::vector<const scene::Camera*>> select_cameras(const scene::Scene& scene,
                                                                 const std::string& selection, std::string& error);

/// The settings in force for the base (variant == nullptr) or a variant, with --set, --seed, --threads and --cache
/// applied. Returns nullopt and sets `error` (naming the key) if a --set is refused.
std::optional<scene::Settings> settings_in_force(const scene::Scene& scene, const scene::Variant* variant,
                                                 const RenderOptions& options, std::string& error);

/// Refuses settings a render cannot sensibly run with: more than 2^31 camera samples
/// (image.width * image.height * gather.antialias^2). Returns an error message naming the settings, or nullopt.
std::optional<std::string> refuse_absurd(const scene::Settings& settings);

/// The machine's physical memory in bytes (0 if unknown: nothing is refused then).
std::uint64_t physical_memory();

/// Refuses a render whose images would not fit in `memory_bytes` (by default the machine's physical memory):
/// about 64 bytes a pixel for the image, the sample counts and the gather's buffers (measured: 50 at 2048 x 2048),
/// 32 more with the mesh image and 12 with the sample image. Returns a message naming the figures, or nullopt.
std::optional<std::string> refuse_too_big(const scene::Settings& settings, bool mesh, bool samples_image,
                                          std::uint64_t memory_bytes = physical_memory());

/// Prints "thrifty: <message>\n" on stderr.
void print_error(std::string_view message);

}  // namespace thrifty::cli
