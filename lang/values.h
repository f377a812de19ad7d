#pragma once
/// The values a scene-language expression or declaration can hold. Private to lang/.
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "lang/scene/scene.h"
#include "lang/shapes.h"

namespace thrifty::lang {

/// A material as written: the plain scene material it will become.
struct MaterialValue {
  scene::Material material;
};

/// One finished object's triangles in world space, before it is placed into the scene.
struct PendingMesh {
  TriangleSet triangles;
  std::shared_ptr<const MaterialValue> material;  ///< null: none yet (a union's or the default grey applies)
  bool double_sided = false;
  std::string name;
  scene::SourceLocation where;
};

/// An object: one mesh, or a union's meshes.
struct ObjectValue {
  std::vector<PendingMesh> meshes;
};

using MaterialRef = std::shared_ptr<const MaterialValue>;
using ObjectRef = std::shared_ptr<const ObjectValue>;

/// A value: number, boolean, vector (colours are vectors), string, material or object.
using Value = std::variant<double, bool, glm::dvec3, std::string, MaterialRef, ObjectRef>;

/// "a number", "a vector", ... for messages.
std::string type_name(const Value& v);
/// Short printable form: 1.5, <1, 2, 3>, "text", true, a material, an object.
std::string value_text(const Value& v);
/// A number as printed in messages (%g).
std::string number_text(double v);
/// A vector as printed in messages: <1, 0.5, 0>.
std::string vector_text(glm::dvec3 v);

}  // namespace thrifty::lang
