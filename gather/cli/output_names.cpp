#include "gather/cli/output_names.h"

namespace thrifty::cli {
namespace {

std::size_t extension_start(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t name = slash == std::string::npos ? 0 : slash + 1;
  std::size_t dot = path.find_last_of('.');
  // A leading dot names a hidden file, not an extension.
  if (dot == std::string::npos || dot <= name) return path.size();
  return dot;
}

bool variant_sets_output(const scene::Variant& variant) {
  for (const scene::SettingAssignment& a : variant.assignments)
    if (a.key == "image.output") return true;
  return false;
}

}  // namespace

std::string without_extension(const std::string& path) { return path.substr(0, extension_start(path)); }

std::string with_suffix(const std::string& path, std::string_view suffix) {
  std::size_t dot = extension_start(path);
  return path.substr(0, dot) + "-" + std::string(suffix) + path.substr(dot);
}

std::string image_path_for(const std::string& cli_output, const scene::Settings& resolved,
                           const scene::Variant* variant) {
  if (!cli_output.empty()) return variant ? with_suffix(cli_output, variant->name) : cli_output;
  if (variant && !variant_sets_output(*variant)) return with_suffix(resolved.image.output, variant->name);
  return resolved.image.output;
}

OutputPaths output_paths_for(const std::string& image_path) {
  std::string stem = without_extension(image_path);
  return {image_path, stem + ".stats.json", stem + "-mesh.png", stem + "-samples.exr"};
}

}  // namespace thrifty::cli
