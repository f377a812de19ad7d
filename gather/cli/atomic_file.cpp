#include "gather/cli/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <signal.h>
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
  remove_stale_temporaries(path);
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

namespace {

FileWriter text_writer(const std::string& path, std::string_view text) {
  return [path, text](const std::string& temporary) -> std::optional<std::string> {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot write '" + path + "': " + std::strerror(errno);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) return "cannot write '" + path + "': write failed";
    return std::nullopt;
  };
}

FileWriter image_writer(const std::string& path, const gather::Image& image, double exposure) {
  return [path, &image, exposure](const std::string& temporary) -> std::optional<std::string> {
    std::optional<std::string> error = gather::write_image(temporary, image, exposure);
    if (!error) return std::nullopt;
    // Name the real output rather than the temporary file in the message.
    std::string prefix = "cannot write '" + temporary + "': ";
    if (error->rfind(prefix, 0) == 0) return "cannot write '" + path + "': " + error->substr(prefix.size());
    return error;
  };
}

std::optional<std::string> unknown_format(const std::string& path) {
  if (gather::image_format_for(path)) return std::nullopt;
  return "cannot write '" + path + "': unknown image format; known: " + std::string(gather::known_image_extensions());
}

}  // namespace

std::optional<std::string> write_text_atomically(const std::string& path, std::string_view text) {
  return write_atomically(path, text_writer(path, text));
}

std::optional<std::string> write_image_atomically(const std::string& path, const gather::Image& image,
                                                  double exposure) {
  if (auto e = unknown_format(path)) return e;
  return write_atomically(path, image_writer(path, image, exposure));
}

StagedFiles::~StagedFiles() { discard(); }

void StagedFiles::discard() {
  std::error_code ignored;
  for (const auto& [temporary, target] : staged_) fs::remove(temporary, ignored);
  staged_.clear();
}

std::optional<std::string> StagedFiles::add(const std::string& path, const FileWriter& write) {
  remove_stale_temporaries(path);
  std::string temporary = temporary_path_for(path);
  staged_.emplace_back(temporary, path);
  std::optional<std::string> error = write(temporary);
  if (error) discard();
  else sync_file(temporary);
  return error;
}

std::optional<std::string> StagedFiles::add_text(const std::string& path, std::string_view text) {
  return add(path, text_writer(path, text));
}

std::optional<std::string> StagedFiles::add_image(const std::string& path, const gather::Image& image,
                                                  double exposure) {
  if (auto e = unknown_format(path)) return discard(), e;
  return add(path, image_writer(path, image, exposure));
}

std::optional<std::string> StagedFiles::commit() {
  std::optional<std::string> error;
  for (const auto& [temporary, target] : staged_)
    if (!error && std::rename(temporary.c_str(), target.c_str()) != 0)
      error = "cannot replace '" + target + "': " + std::strerror(errno);
  discard();  // after a failed rename, the rest are removed
  return error;
}

int remove_stale_temporaries(const std::string& path) {
  const fs::path p(path);
  const std::string prefix = "." + p.stem().string() + ".tmp-", ext = p.extension().string();
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    // Only a process that does not exist any more (ESRCH) leaves a stale file; a live one may be writing it.
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    removed += fs::remove(it->path(), ignored) ? 1 : 0;
  }
  return removed;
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
  // ".png" is a hidden file without an extension, not a PNG image without a name.
  if (image && fs::path(path).extension().empty())
    return "cannot write '" + path + "': the name has nothing before its extension";
  std::string where = folder.empty() ? std::string(".") : folder.string();
  if (::access(where.c_str(), W_OK) != 0) return "cannot write '" + path + "': folder '" + where + "' is not writable";
  return std::nullopt;
}

}  // namespace thrifty::cli
