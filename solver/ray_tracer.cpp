#include "solver/ray_tracer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace thrifty::solver {
namespace {

// Embree reports errors through a callback; keep the first message so construction can name the cause.
struct DeviceErrors {
  std::mutex mutex;
  std::string first;
};

void on_device_error(void* user, RTCError code, const char* message) {
  auto* errors = static_cast<DeviceErrors*>(user);
  std::lock_guard<std::mutex> lock(errors->mutex);
  if (errors->first.empty()) errors->first = "Embree error " + std::to_string(code) + ": " + (message ? message : "");
}

// Rays are shortened at each end by this share of the coordinates' magnitude there (docs/solver.md, "The
// tracer's epsilon"): about 84 ulps of a float, so that a ray leaving a surface never meets that surface again,
// whatever the scene's scale, and local, so that a huge sky sphere far away does not widen it near the objects.
constexpr float kRelativeEpsilon = 1e-5f;
// The floor under it, for a point at the very origin on a plane along the axes (exact in float there).
constexpr float kSmallestEpsilon = 1e-20f;

float largest_coordinate(glm::vec3 p) { return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}); }

RTCRay make_ray(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) {
  RTCRay ray;
  ray.org_x = origin.x;
  ray.org_y = origin.y;
  ray.org_z = origin.z;
  ray.dir_x = direction.x;
  ray.dir_y = direction.y;
  ray.dir_z = direction.z;
  ray.tnear = t_near;
  ray.tfar = t_far;
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  return ray;
}

// The triangles of one Embree geometry: their indices in the soup and their normals (right-handed:
// cross(c1 - c0, c2 - c0), the soup's convention), and what they are: front-only, no_shadow.
struct TriangleSet {
  std::vector<std::uint32_t> index;
  std::vector<glm::vec3> normal;
  bool front_only = false;
  bool no_shadow = false;
};

// The context of every query. `camera`: the query meets the no_shadow triangles too (intersect_seen()). `sets`:
// for back_at()'s filter, which keeps only hits on the back of an ordinary triangle (the front-only geometry's
// own filter has already dropped its backs), so that query reports whether any back lies in the ray's interval,
// whatever Embree would have reported first there.
struct QueryContext {
  RTCIntersectContext base;  // first member: Embree hands the filters a pointer to it
  bool camera = false;
  const TriangleSet* sets = nullptr;
};

QueryContext query_context(bool camera) {
  QueryContext context;
  rtcInitIntersectContext(&context.base);
  context.camera = camera;
  return context;
}

// Embree's intersect filter of the front-only and the no_shadow geometries: a hit on a front-only triangle's back
// is ignored, so the ray goes on to the coincident triangle that faces it; a no_shadow triangle is met by camera
// queries only.
void intersect_filter(const RTCFilterFunctionNArguments* args) {
  const auto* set = static_cast<const TriangleSet*>(args->geometryUserPtr);
  const bool camera = reinterpret_cast<const QueryContext*>(args->context)->camera;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (set->no_shadow && !camera) {
      args->valid[i] = 0;
      continue;
    }
    if (!set->front_only) continue;
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    if (glm::dot(set->normal[RTCHitN_primID(args->hit, args->N, i)], d) > 0.0f) args->valid[i] = 0;
  }
}

// Embree's occluded filter of the no_shadow geometries: they block no segment.
void pass_through_filter(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

void backs_only_filter(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned geometry = RTCHitN_geomID(args->hit, args->N, i);
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    if (geometry != 0 || !(glm::dot(context->sets[0].normal[RTCHitN_primID(args->hit, args->N, i)], d) > 0.0f))
      args->valid[i] = 0;
  }
}

}  // namespace

struct RayTracer::Impl {
  DeviceErrors errors;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::uint32_t triangles = 0;
  /// Per soup triangle: the largest of its corners' coordinates weighted by its unit normal's, sum_k |c_k| |n_k|,
  /// the magnitude whose rounding moves the triangle's plane in Embree's arithmetic (0 for a plane along the axes).
  std::vector<float> plane_scale;
  /// Geometry g = front_only + 2 * no_shadow: 0 the ordinary triangles, 1 the front-only ones, 2 and 3 the same
  /// of no_shadow meshes.
  TriangleSet sets[4];

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void fail_if_error(const char* what) {
    std::lock_guard<std::mutex> lock(errors.mutex);
    if (!errors.first.empty()) throw std::runtime_error(std::string(what) + ": " + errors.first);
  }

  void attach(std::span<const glm::vec3> corners, TriangleSet& set, unsigned id);
  Hit hit_of(const RTCRayHit& query) const;
  Hit nearest(const RTCRay& ray, bool camera = false) const;
  bool segment_ray(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle, std::uint32_t to_triangle,
                   RTCRay& ray) const;
  float epsilon_at(glm::vec3 p, std::uint32_t triangle) const {
    float scale = largest_coordinate(p);
    if (triangle < plane_scale.size()) scale = std::max(scale, plane_scale[triangle]);
    return std::max(kRelativeEpsilon * scale, kSmallestEpsilon);
  }
};

// The nearest hit of a finished query, or an invalid Hit.
Hit RayTracer::Impl::hit_of(const RTCRayHit& query) const {
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.valid = true;
  hit.t = query.ray.tfar;
  hit.triangle = sets[query.hit.geomID].index[query.hit.primID];
  hit.u = query.hit.u;
  hit.v = query.hit.v;
  return hit;
}

Hit RayTracer::Impl::nearest(const RTCRay& ray, bool camera) const {
    QueryContext context = query_context(camera);
    RTCRayHit query;
    query.ray = ray;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context.base, &query);
    return hit_of(query);
}

// A segment's ray: direction = to - from, t in (0, 1) trimmed at each end by that end's epsilon.
bool RayTracer::Impl::segment_ray(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle,
                                  std::uint32_t to_triangle, RTCRay& ray) const {
    glm::vec3 d = to - from;
    float length = glm::length(d);
    const float near = epsilon_at(from, from_triangle), far = epsilon_at(to, to_triangle);
    if (!(length > near + far)) return false;
    ray = make_ray(from, d, near / length, 1.0f - far / length);
    return true;
}

// Attaches the triangles of `set` as Embree geometry `id` (see `sets`).
void RayTracer::Impl::attach(std::span<const glm::vec3> corners, TriangleSet& set, unsigned id) {
  set.front_only = (id & 1u) != 0;
  set.no_shadow = (id & 2u) != 0;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const std::size_t count = set.index.size();
  // rtcSetNewGeometryBuffer pads the vertex buffer as Embree's SSE loads require.
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * count));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
  fail_if_error("cannot allocate the ray-tracing buffers");
  for (std::size_t t = 0; t < count; ++t) {
    const glm::vec3* c = &corners[3 * static_cast<std::size_t>(set.index[t])];
    for (int k = 0; k < 3; ++k) {
      vertices[9 * t + 3 * k + 0] = c[k].x;
      vertices[9 * t + 3 * k + 1] = c[k].y;
      vertices[9 * t + 3 * k + 2] = c[k].z;
      indices[3 * t + k] = static_cast<unsigned>(3 * t + k);
    }
    set.normal.push_back(glm::cross(c[1] - c[0], c[2] - c[0]));
    const float length = glm::length(set.normal.back());
    const glm::vec3 n = length > 0.0f ? glm::abs(set.normal.back()) / length : glm::vec3(1.0f);
    float scale = 0.0f;
    for (int k = 0; k < 3; ++k) scale = std::max(scale, glm::dot(glm::abs(c[k]), n));
    plane_scale[set.index[t]] = std::isfinite(scale) ? scale : 0.0f;
  }
  if (set.front_only || set.no_shadow) {
    rtcSetGeometryUserData(geometry, &set);
    rtcSetGeometryIntersectFilterFunction(geometry, intersect_filter);
  }
  if (set.no_shadow) rtcSetGeometryOccludedFilterFunction(geometry, pass_through_filter);
  rtcCommitGeometry(geometry);
  rtcAttachGeometryByID(scene, geometry, id);
  rtcReleaseGeometry(geometry);
}

RayTracer::RayTracer(std::span<const glm::vec3> corners, std::span<const std::uint8_t> front_only,
                     std::span<const std::uint8_t> no_shadow)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw std::runtime_error("cannot create the Embree device (error " +
                                          std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(m.device, on_device_error, &m.errors);
  m.scene = rtcNewScene(m.device);
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);

  m.triangles = static_cast<std::uint32_t>(corners.size() / 3);
  m.plane_scale.assign(m.triangles, 0.0f);

  for (std::uint32_t t = 0; t < m.triangles; ++t) {
    const unsigned front = t < front_only.size() && front_only[t] ? 1 : 0;
    const unsigned pass = t < no_shadow.size() && no_shadow[t] ? 2 : 0;
    m.sets[front + pass].index.push_back(t);
  }
  for (unsigned g = 0; g < 4; ++g)
    if (!m.sets[g].index.empty()) m.attach(corners, m.sets[g], g);
  rtcCommitScene(m.scene);
  m.fail_if_error("cannot build the ray-tracing scene");
}

RayTracer::~RayTracer() = default;
RayTracer::RayTracer(RayTracer&&) noexcept = default;
RayTracer& RayTracer::operator=(RayTracer&&) noexcept = default;

Hit RayTracer::intersect(glm::vec3 origin, glm::vec3 direction, float t_max, std::uint32_t origin_triangle) const {
  float length = glm::length(direction);
  if (!(length > 0.0f) || impl_->triangles == 0) return {};
  return impl_->nearest(make_ray(origin, direction, impl_->epsilon_at(origin, origin_triangle) / length, t_max));
}

Hit RayTracer::intersect_seen(glm::vec3 origin, glm::vec3 direction, float t_max,
                              std::uint32_t origin_triangle) const {
  float length = glm::length(direction);
  if (!(length > 0.0f) || impl_->triangles == 0) return {};
  return impl_->nearest(make_ray(origin, direction, impl_->epsilon_at(origin, origin_triangle) / length, t_max), true);
}

bool RayTracer::back_at(glm::vec3 origin, glm::vec3 direction, float t, float tolerance) const {
  if (impl_->triangles == 0 || !(glm::length(direction) > 0.0f)) return false;
  RTCRay ray = make_ray(origin, direction, std::max(0.0f, t - tolerance), t + tolerance);
  QueryContext context = query_context(false);
  context.base.filter = backs_only_filter;
  context.sets = impl_->sets;
  rtcOccluded1(impl_->scene, &context.base, &ray);
  return ray.tfar < 0.0f;
}

bool RayTracer::occluded(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle,
                         std::uint32_t to_triangle) const {
  RTCRay ray;
  if (impl_->triangles == 0 || !impl_->segment_ray(from, to, from_triangle, to_triangle, ray)) return false;
  QueryContext context = query_context(false);
  rtcOccluded1(impl_->scene, &context.base, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

void RayTracer::occluded(std::span<const Segment> segments, std::span<std::uint8_t> blocked) const {
  constexpr std::size_t kBatch = 64;
  RTCRay rays[kBatch];
  std::size_t index[kBatch];
  QueryContext context = query_context(false);
  for (std::size_t start = 0; start < segments.size(); start += kBatch) {
    std::size_t end = std::min(segments.size(), start + kBatch), count = 0;
    for (std::size_t i = start; i < end; ++i) {
      blocked[i] = 0;
      const Segment& s = segments[i];
      if (impl_->triangles > 0 && impl_->segment_ray(s.from, s.to, s.from_triangle, s.to_triangle, rays[count]))
        index[count++] = i;
    }
    if (count == 0) continue;
    rtcOccluded1M(impl_->scene, &context.base, rays, static_cast<unsigned>(count), sizeof(RTCRay));
    for (std::size_t k = 0; k < count; ++k) blocked[index[k]] = rays[k].tfar < 0.0f ? 1 : 0;
  }
}

Hit RayTracer::nearest_blocker_to_end(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle,
                                      std::uint32_t to_triangle) const {
  RTCRay ray;
  if (impl_->triangles == 0 || !impl_->segment_ray(to, from, to_triangle, from_triangle, ray)) return {};
  return impl_->nearest(ray);
}

float RayTracer::epsilon_at(glm::vec3 p, std::uint32_t triangle) const { return impl_->epsilon_at(p, triangle); }

float RayTracer::epsilon_on(const glm::vec3 (&corner)[3], std::uint32_t triangle) const {
  // epsilon_at grows with the largest coordinate, which over a triangle is largest at a corner.
  return std::max({impl_->epsilon_at(corner[0], triangle), impl_->epsilon_at(corner[1], triangle),
                   impl_->epsilon_at(corner[2], triangle)});
}
std::uint32_t RayTracer::triangle_count() const { return impl_->triangles; }

}  // namespace thrifty::solver
