#include "gather/cli/tile_part.h"

#include <cstring>
#include <filesystem>
#include <span>

#include "solver/solution_file.h"

namespace thrifty::cli {
namespace {

constexpr char kMagic[] = "thrifty-part\n";  // 13 bytes and a version word
constexpr std::uint32_t kPartVersion = 1;

// FNV-1a over bytes: stable on every machine of a farm, which is all a part's identity needs.
std::uint64_t hash_bytes(std::uint64_t h, const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// A text and its length, so that ("ab", "c") and ("a", "bc") differ.
std::uint64_t hash_text(std::uint64_t h, std::string_view text) {
  const std::uint64_t size = text.size();
  return hash_bytes(hash_bytes(h, text.data(), text.size()), &size, sizeof size);
}

std::uint64_t hash_vec(std::uint64_t h, const glm::vec3& v) { return hash_bytes(h, &v[0], 3 * sizeof(float)); }

// Settings that do not change a pixel: the thread count and where files go.
bool ignored_setting(std::string_view key) {
  return key == "threads" || key == "image.output" || key == "radiosity.cache";
}

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_text(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<std::uint8_t> bytes;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> b) : bytes_(b) {}
  template <typename T>
  bool get(T& v) {
    if (bytes_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool get_text(std::string& s) {
    std::uint32_t n = 0;
    if (!get(n) || n > 4096 || bytes_.size() - at_ < n) return false;
    s.assign(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return true;
  }
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

void put_identity(Writer& w, const PartIdentity& id) {
  w.put(id.scene_hash), w.put(id.settings_hash), w.put(id.width), w.put(id.height), w.put(id.count);
  w.put(id.antialias), w.put(id.samples), w.put(id.exposure);
  w.put_text(id.method);
}

bool get_identity(Reader& r, PartIdentity& id) {
  return r.get(id.scene_hash) && r.get(id.settings_hash) && r.get(id.width) && r.get(id.height) &&
         r.get(id.count) && r.get(id.antialias) && r.get(id.samples) && r.get(id.exposure) && r.get_text(id.method);
}

// The tile's rectangle must be the one the split gives it, inside an image of a sane size.
bool plausible(const PartIdentity& id, std::int32_t index, const gather::PixelRect& rect) {
  if (id.width < 1 || id.height < 1 || id.width > 16384 || id.height > 16384) return false;
  if (id.count < 1 || id.count > id.height || index < 0 || index >= id.count) return false;
  return rect == farm_tile(index, id.count, id.width, id.height);
}

}  // namespace

gather::PixelRect farm_tile(int index, int count, int width, int height) {
  auto row = [&](int i) { return static_cast<int>(static_cast<std::int64_t>(i) * height / count); };
  return {0, row(index), width, row(index + 1)};
}

PartIdentity part_identity(const solver::InputGeometry& geometry, const scene::Settings& settings,
                           const scene::Camera& camera, int count) {
  PartIdentity id;
  id.scene_hash = solver::solution_key(geometry, settings.radiosity, settings.seed).combined();
  std::uint64_t h = 0xcbf29ce484222325ull;  // the FNV offset basis
  for (const scene::SettingInfo& info : scene::setting_table())
    if (!ignored_setting(info.key)) h = hash_text(hash_text(h, info.key), scene::setting_text(settings, info.key));
  h = hash_vec(hash_vec(hash_vec(h, camera.location), camera.look_at), camera.up);
  id.settings_hash = hash_text(h, std::to_string(camera.fov));
  id.width = settings.image.width, id.height = settings.image.height, id.count = count;
  id.antialias = std::max(1, settings.gather.antialias), id.samples = settings.gather.samples;
  id.exposure = settings.image.exposure;
  id.method = std::string(scene::to_string(settings.gather.method));
  return id;
}

std::string part_path_for(const std::string& image_path, int index, int count) {
  std::filesystem::path p(image_path);
  p.replace_extension();
  return p.string() + ".tile-" + std::to_string(index) + "-of-" + std::to_string(count) + ".part";
}

std::vector<std::uint8_t> encode_part(const TilePart& part) {
  Writer w;
  w.bytes.assign(kMagic, kMagic + 13);
  w.put(kPartVersion);
  put_identity(w, part.identity);
  const gather::PixelRect& r = part.pixels.rect;
  w.put(part.index), w.put(part.seconds), w.put(r.x0), w.put(r.y0), w.put(r.x1), w.put(r.y1);
  w.put(static_cast<std::uint8_t>(part.pixels.counts.empty() ? 0 : 1));
  for (const glm::vec3& p : part.pixels.radiance) w.put(p.x), w.put(p.y), w.put(p.z);
  for (const gather::SampleCounts& c : part.pixels.counts) w.put(c.visibility), w.put(c.form_factor);
  w.put(solver::solution_checksum(w.bytes));
  return std::move(w.bytes);
}

std::optional<TilePart> decode_part(const std::vector<std::uint8_t>& bytes, std::string& error) {
  if (bytes.size() < 17 || std::memcmp(bytes.data(), kMagic, 13) != 0)
    return (error = "is not a thrifty part file (written by render --tile)"), std::nullopt;
  std::span<const std::uint8_t> body(bytes.data(), bytes.size() - 8);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), 8);
  if (stored != solver::solution_checksum(body))
    return (error = "is corrupt or truncated (its checksum does not match)"), std::nullopt;
  Reader r(body.subspan(13));
  std::uint32_t version = 0;
  TilePart part;
  gather::PixelRect& rect = part.pixels.rect;
  std::uint8_t counted = 0;
  if (!r.get(version) || version != kPartVersion)
    return (error = "has part format version " + std::to_string(version) + "; this thrifty reads version 1 only"),
           std::nullopt;
  bool ok = get_identity(r, part.identity) && r.get(part.index) && r.get(part.seconds) && r.get(rect.x0) &&
            r.get(rect.y0) && r.get(rect.x1) && r.get(rect.y1) && r.get(counted);
  if (!ok || !plausible(part.identity, part.index, rect) || counted > 1)
    return (error = "has a damaged header"), std::nullopt;
  const std::size_t need = rect.area() * (12 + (counted ? 16 : 0));
  if (r.left() != need) return (error = "is truncated (its pixels do not fill it)"), std::nullopt;
  part.pixels.radiance.resize(rect.area());
  for (glm::vec3& p : part.pixels.radiance) r.get(p.x), r.get(p.y), r.get(p.z);
  if (counted) part.pixels.counts.resize(rect.area());
  for (gather::SampleCounts& c : part.pixels.counts) r.get(c.visibility), r.get(c.form_factor);
  return part;
}

}  // namespace thrifty::cli
