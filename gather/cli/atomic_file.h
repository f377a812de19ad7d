#pragma once
/// Writing output files so that a reader never sees half a file and a failed or interrupted run leaves the
/// previous file intact: write a temporary file in the same folder, flush it to disk, then rename it over the
/// target. Not safe against two runs writing the same path at once beyond "one of them wins".
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gather/image/image.h"

namespace thrifty::cli {

/// The temporary name used for `path`: ".STEM.tmp-PID.EXT" in the same folder, keeping the extension so the
/// image writer picks the same format.
std::string temporary_path_for(const std::string& path);

/// Writes a file at the given (temporary) path; returns an error message or nullopt.
using FileWriter = std::function<std::optional<std::string>(const std::string& temporary_path)>;

/// Runs `write` on the temporary name, then renames it over `path`. On any failure the temporary file is
/// removed, `path` is left as it was, and the error message is returned.
std::optional<std::string> write_atomically(const std::string& path, const FileWriter& write);

/// write_atomically for a text file.
std::optional<std::string> write_text_atomically(const std::string& path, std::string_view text);

/// write_atomically for an image (format from the extension; exposure for .png and .jpg only).
std::optional<std::string> write_image_atomically(const std::string& path, const gather::Image& image,
                                                  double exposure);

/// Several files that must be replaced together (an image and its statistics): each is written to its temporary
/// name by add_*, and commit() renames them all over their targets in the order added. A failed add, or
/// destruction before commit(), removes every temporary and leaves every target as it was. Stale temporaries of
/// the same target left by a process that no longer runs (a killed run) are removed on the way.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  std::optional<std::string> add(const std::string& path, const FileWriter& write);
  std::optional<std::string> add_text(const std::string& path, std::string_view text);
  std::optional<std::string> add_image(const std::string& path, const gather::Image& image, double exposure);
  /// Renames every staged file over its target; returns the first error (the later files stay unreplaced).
  std::optional<std::string> commit();

 private:
  void discard();
  std::vector<std::pair<std::string, std::string>> staged_;  ///< (temporary, target)
};

/// Removes the temporaries of `path` (".STEM.tmp-PID.EXT") whose process no longer runs; returns how many.
int remove_stale_temporaries(const std::string& path);

/// Checks up front that `path` could be written: a known image extension (if `image`), an existing folder, and
/// not a folder itself. Returns an error message or nullopt.
std::optional<std::string> check_output_path(const std::string& path, bool image);

}  // namespace thrifty::cli
