// camera { location <v> look_at <v> [up <v>] [fov F | angle A] }
#include <cmath>

#include <glm/geometric.hpp>

#include "lang/statements.h"

namespace thrifty::lang {

void read_camera(Evaluator& ev, Cursor& outer, const Item& word, SceneBuilder& b) {
  if (b.scene.camera) {
    const scene::SourcePosition& p = b.scene.camera->where.position;
    ev.fail(word, "a second camera (the first is at " + p.file + ":" + std::to_string(p.line) + ")");
  }
  Cursor c(ev, expect_block(ev, outer, word));
  scene::Camera camera;
  camera.where = ev.location(word);
  while (std::optional<Item> item = c.next()) {
    std::string_view w = word_of(*item);
    if (w == "location") {
      camera.location = glm::vec3(read_vector(ev, c, "the camera location"));
    } else if (w == "look_at") {
      camera.look_at = glm::vec3(read_vector(ev, c, "the point the camera looks at"));
    } else if (w == "up") {
      camera.up = glm::vec3(read_vector(ev, c, "the camera's up direction"));
    } else if (w == "fov" || w == "angle") {
      Item value = need_item(ev, c, "the field of view in degrees");
      double degrees = ev.number(value, "(degrees) after '" + std::string(w) + "'");
      if (!(degrees > 0 && degrees < 180))
        ev.fail(value, std::string(w) + " must be between 0 and 180 degrees, found " + number_text(degrees));
      if (w == "fov") {
        camera.fov = degrees;
        b.camera_angle.reset();
      } else {
        b.camera_angle = degrees;
      }
    } else if (!read_pov_camera_item(ev, c, *item, camera, b)) {
      misplaced(ev, *item, "in a camera", "location, look_at, up, fov or angle");
    }
  }
  finish_pov_camera(ev, word, camera, b);
  glm::vec3 view = camera.look_at - camera.location;
  if (glm::length(view) == 0) ev.fail(word, "the camera looks at its own location");
  if (glm::length(glm::cross(camera.up, view)) <= 1e-6f * glm::length(camera.up) * glm::length(view))
    ev.fail(word, "the camera's up direction is parallel to its view direction");
  b.scene.camera = camera;
}

}  // namespace thrifty::lang
