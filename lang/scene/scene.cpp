#include "lang/scene/scene.h"

namespace thrifty::scene {

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangle_count();
  return n;
}

std::vector<std::uint32_t> Scene::emitters() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < meshes.size(); ++i)
    if (materials.at(meshes[i].material).emits()) out.push_back(i);
  return out;
}

const Variant* Scene::find_variant(std::string_view name) const {
  for (const Variant& v : variants)
    if (v.name == name) return &v;
  return nullptr;
}

const Camera* Scene::find_camera(std::string_view name) const {
  for (const Camera& c : named_cameras)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace thrifty::scene
