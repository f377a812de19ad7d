#include "gather/cli/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "gather/image/image_io.h"

namespace thrifty::cli {
namespace {

namespace fs = std::filesystem;

// Flushes the temporary file to disk so the rename never exposes an empty file after a crash.
void sync_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string temporary_path_for(const std::string& path) {
  fs::path p(path);
  std::string name(1, '.');
  name += p.stem().string();
  name += ".tmp-" + std::to_string(::getpid());
  name += p.extension().string();
  return (p.parent_path() / name).string();
}

std::optional<std::string> write_atomically(const std::string& path, const FileWriter& write) {
  std::string temporary = temporary_path_for(path);
  std::optional<std::string> error = write(temporary);
  if (!error) {
    sync_file(temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
      error = "cannot replace '" + path + "': " + std::strerror(errno);
  }
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  }
  return error;
}

std::optional<std::string> write_text_atomically(const std::string& path, std::string_view text) {
  return write_atomically(path, [&](const std::string& temporary) -> std::optional<std::string> {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write '" + path + "': " + std::strerror(errno);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) return "cannot write '" + path + "': write failed";
    return std::nullopt;
  });
}

std::optional<std::string> write_image_atomically(const std::string& path, const gather::Image& image,
                                                  double exposure) {
  if (!gather::image_format_for(path))
    return "cannot write '" + path + "': unknown image format; known: " +
           std::string(gather::known_image_extensions());
  return write_atomically(path, [&](const std::string& temporary) -> std::optional<std::string> {
    std::optional<std::string> error = gather::write_image(temporary, image, exposure);
    if (!error) return std::nullopt;
    // Name the real output rather than the temporary file in the message.
    std::string prefix = "cannot write '" + temporary + "': ";
    if (error->rfind(prefix, 0) == 0) return "cannot write '" + path + "': " + error->substr(prefix.size());
    return error;
  });
}

std::optional<std::string> check_output_path(const std::string& path, bool image) {
  if (path.empty()) return std::string("the output path is empty");
  if (image && !gather::image_format_for(path))
    return "unknown image format for '" + path + "'; known: " + std::string(gather::known_image_extensions());
  std::error_code ec;
  fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec))
    return "cannot write '" + path + "': folder '" + folder.string() + "' does not exist";
  if (fs::is_directory(path, ec)) return "cannot write '" + path + "': it is a folder";
  std::string where = folder.empty() ? std::string(".") : folder.string();
  if (::access(where.c_str(), W_OK) != 0) return "cannot write '" + path + "': folder '" + where + "' is not writable";
  return std::nullopt;
}

}  // namespace thrifty::cli
