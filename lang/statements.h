#pragma once
/// The statements of the language: objects, materials, camera, settings, and the scene they build.
/// Private to lang/.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/evaluator.h"

namespace thrifty::lang {

/// What the top-level statements build up: the scene plus what is resolved only at the end.
struct SceneBuilder {
  scene::Scene& scene;
  std::map<const MaterialValue*, std::uint32_t> material_index;
  std::vector<MaterialRef> used_materials;  ///< keeps material_index's keys alive
  std::optional<std::uint32_t> default_material;
  std::optional<double> camera_angle;  ///< horizontal degrees from `angle`, turned into fov at the end
  std::size_t triangles = 0;           ///< in scene.meshes so far, against kMaxTriangles
  double emitted_power = 0.0;          ///< pi * L_e * A summed over the emitters so far, against kMaxEmittedPower
};

/// Most power (pi * L_e * A, the brightest channel; emission is front-only) the emitters may give in
/// all, so that the solver's sums of power stay finite in single precision (float overflows near 3.4e38).
constexpr double kMaxEmittedPower = 1e34;

/// True for the words that start an object: triangle polygon box sphere cylinder cone disc mesh union object.
bool is_object_word(std::string_view word);
/// The block item after `word`, or an error "expected '{' after 'sphere'".
Item expect_block(Evaluator& ev, Cursor& c, const Item& word);
/// Reads an object from its word and block (objects.cpp).
ObjectRef read_object(Evaluator& ev, const Item& word, const Item& block);
/// Reads `material { ... }` or `material Name` after the word `material` (materials.cpp).
MaterialRef read_material(Evaluator& ev, Cursor& c, const Item& word);
/// Reads a material block.
MaterialRef read_material_block(Evaluator& ev, const Item& word, const Item& block);
/// Reads the next item as a vector; `what` names it ("the sphere's centre"). Errors at the end of the list
/// if there is none.
glm::dvec3 read_vector(Evaluator& ev, Cursor& c, std::string_view what);
double read_number(Evaluator& ev, Cursor& c, std::string_view what);
/// Reads the next item as a whole number in [lo, hi].
int read_integer(Evaluator& ev, Cursor& c, std::string_view what, int lo, int hi);
/// The next item, or an error "missing WHAT before '}'".
Item need_item(Evaluator& ev, Cursor& c, std::string_view what);
/// Takes a ',' or fails "missing ',' after WHAT".
void read_comma(Evaluator& ev, Cursor& c, std::string_view after);
/// The error for an item that has no place here ("'open' is not allowed in a box").
[[noreturn]] void misplaced(Evaluator& ev, const Item& item, std::string_view where, std::string_view expected);

/// Reads a settings block into `target`, with keys prefixed by `prefix` ("gather."); each assignment is also
/// appended to `record` when given (settings_block.cpp).
void read_settings(Evaluator& ev, const Item& block, const std::string& prefix, scene::Settings& target,
                   std::vector<scene::SettingAssignment>* record);
/// Reads `variant "name" { ... }` after the word.
void read_variant(Evaluator& ev, Cursor& c, const Item& word, SceneBuilder& builder);
/// Reads `camera { ... }` after the word (camera_block.cpp).
void read_camera(Evaluator& ev, Cursor& c, const Item& word, SceneBuilder& builder);
/// Reads the scene items of a cursor (statements.cpp).
void read_scene(Evaluator& ev, Cursor& c, SceneBuilder& builder);
/// Places an object's meshes into the scene.
void add_object(Evaluator& ev, SceneBuilder& builder, const ObjectValue& object);

}  // namespace thrifty::lang
