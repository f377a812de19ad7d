// The entry points: read the file, run -D definitions, evaluate the items, then the whole-scene checks.
#include "lang/parse.h"

#include <cmath>
#include <numbers>

#include "lang/statements.h"

namespace thrifty::lang {
namespace {

scene::SourceLocation file_location(const std::string& name) {
  scene::SourceLocation where;
  where.position.file = name;
  return where;
}

// Paper-independent: POV-Ray's `angle` is horizontal; the scene stores the vertical field of view.
double vertical_fov(double horizontal_degrees, const scene::ImageSettings& image) {
  double aspect = static_cast<double>(image.width) / image.height;
  double half = horizontal_degrees * std::numbers::pi / 360.0;
  return 2.0 * std::atan(std::tan(half) / aspect) * 180.0 / std::numbers::pi;
}

void finish(SceneBuilder& b, scene::Diagnostics& diagnostics) {
  scene::Scene& s = b.scene;
  if (s.camera && b.camera_angle) s.camera->fov = vertical_fov(*b.camera_angle, s.settings.image);
  for (const auto& [index, angle] : b.named_camera_angles)
    s.named_cameras[index].fov = vertical_fov(angle, s.settings.image);
  if (!s.camera && !s.named_cameras.empty()) s.camera = s.named_cameras.front();
  if (!s.camera) diagnostics.error(file_location(s.file), "the scene has no camera");
  if (s.emitters().empty())
    diagnostics.warning(file_location(s.file), "no object emits light (no material has emission); the image "
                                               "will be black");
}

void evaluate(Evaluator& ev, SceneBuilder& builder, std::string_view text, const std::string& name) {
  for (const auto& [key, value] : ev.options.defines) ev.declare(key, ev.evaluate_define(key, value), false);
  const SourceFile* file = ev.add_file(name, std::string(text), nullptr);
  std::uint32_t last = 1;
  for (char c : file->text) last += c == '\n';
  scene::SourceLocation end{{name, last, 1}, {}};
  Cursor cursor(ev, file->body(), Context{file, nullptr}, end);
  read_scene(ev, cursor, builder);
  place_lights(ev, builder);
  size_planes(ev, builder);
  place_sky(ev, builder);
}

}  // namespace

ParseResult parse_string(std::string_view text, const std::string& name, const ParseOptions& options) {
  ParseResult result;
  result.scene.file = name;
  SceneBuilder builder{result.scene, {}, {}, {}, {}};
  Evaluator ev(options, result.scene, result.diagnostics);
  try {
    evaluate(ev, builder, text, name);
  } catch (const EvalError& e) {
    result.diagnostics.items.push_back({scene::Severity::error, e.where, e.message, e.source_line});
    return result;
  } catch (const Interrupted&) {
    result.interrupted = true;
    return result;
  }
  finish(builder, result.diagnostics);
  return result;
}

ParseResult parse_file(const std::string& path, const ParseOptions& options) {
  std::string text;
  if (std::optional<std::string> why = read_source_text(path, text, options.progress)) {
    ParseResult result;
    result.scene.file = path;
    if (options.progress && options.progress->cancelled()) result.interrupted = true;
    else result.diagnostics.error(file_location(path), "cannot read scene file: " + *why);
    return result;
  }
  return parse_string(text, path, options);
}

}  // namespace thrifty::lang
