// libFuzzer target: any bytes saved as an .obj or a .ply file and loaded as a mesh must give triangles or an
// error message, never a crash, a sanitizer report or a hang (run with -timeout=2). The extension alternates
// with one bit of a hash of the input rather than with the call count, so a saved crash input replays as the
// same kind of file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "lang/shapes.h"

namespace {

/// Writes the bytes to `path`; false if the file cannot be written.
bool write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

/// One bit of an FNV-1a hash of the bytes: which extension the input is saved with.
bool extension_bit(const std::uint8_t* data, std::size_t size) {
  std::uint32_t h = 2166136261u;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return (h >> 16) & 1u;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string stem = "/tmp/thrifty-fuzz-mesh-" + std::to_string(getpid());
  const std::string path = stem + (extension_bit(data, size) ? ".ply" : ".obj");
  if (!write_file(path, data, size)) return 0;
  thrifty::lang::ShapeResult result = thrifty::lang::load_mesh_file(path);
  (void)result;
  std::remove(path.c_str());
  return 0;
}
