#pragma once
/// The plain scene description that the language produces and every later stage reads.
/// World space, left-handed like POV-Ray (y up by convention). Lengths in scene units, emission as radiance.
/// It knows nothing of how it is parsed or solved.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lang/scene/settings.h"
#include "lang/scene/source_location.h"
#include "lang/scene/texture.h"

namespace thrifty::scene {

/// A Lambertian material. Radiosity (exitance) of a surface: B = pi * emission + diffuse * H.
struct Material {
  std::string name;             ///< declared name, or empty for an inline material
  glm::vec3 diffuse{0.5f};      ///< reflectance per channel, each in [0, 1)
  glm::vec3 emission{0.0f};     ///< emitted radiance L_e per channel, >= 0, front side only
  SourceLocation where;

  bool emits() const { return emission.x > 0 || emission.y > 0 || emission.z > 0; }
};

/// One object's triangles in world space. Each triangle's front normal is normalize(cross(b - a, c - a)).
inline constexpr std::uint32_t kNoTexture = 0xFFFFFFFFu;

struct Mesh {
  std::string name;                        ///< from `name "label"`, or empty
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;      ///< three per triangle, into positions
  std::uint32_t material = 0;              ///< index into Scene::materials
  /// Index into Scene::textures, or kNoTexture. A textured mesh's material holds the texture's mean colour (what
  /// the radiosity solution uses); the gathers shade with the texture (lang/scene/texture.h).
  std::uint32_t texture = kNoTexture;
  bool double_sided = false;               ///< reflects on both sides (emission stays front-only)
  /// POV-Ray's `no_shadow`: the mesh is seen by the camera and lit, but blocks no light on its way between two
  /// surfaces (the solver's and the gathers' visibility pass through it; docs/povray.md, "no_shadow").
  bool casts_shadow = true;
  SourceLocation where;                    ///< where the object was written

  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// A pinhole camera. Screen right = normalize(cross(up, look_at - location)); pixel row 0 is the top.
struct Camera {
  glm::vec3 location{0.0f, 0.0f, -5.0f};
  glm::vec3 look_at{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  double fov = 45.0;  ///< vertical field of view in degrees
  /// The image mirrored left to right (POV-Ray's `right` pointing against its left-handed frame, e.g. a negative
  /// `right` with up y and direction z): the image's right is the frame's left.
  bool mirrored = false;
  std::string name;   ///< `camera "name" { ... }`; empty for the unnamed, default camera
  SourceLocation where;
};

/// A whole scene: what `thrifty check` summarises and `thrifty render` renders.
struct Scene {
  std::string file;                   ///< the main scene file
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;      ///< per textured mesh (a pattern follows its own object's transforms)
  std::optional<Camera> camera;       ///< the default camera: the unnamed one, else the first named; a render needs one
  std::vector<Camera> named_cameras;  ///< `camera "name" { ... }`, in file order
  Settings settings;                  ///< the base settings, defaults overridden by the file's settings block
  std::vector<Variant> variants;      ///< in file order

  std::size_t triangle_count() const;
  /// Indices of the meshes whose material emits.
  std::vector<std::uint32_t> emitters() const;
  /// The variant of that name, or nullptr.
  const Variant* find_variant(std::string_view name) const;
  /// The named camera of that name, or nullptr.
  const Camera* find_camera(std::string_view name) const;
};

}  // namespace thrifty::scene
