// libFuzzer target: any byte string handed to the scene parser must give a result with diagnostics, never a
// crash, a sanitizer report, a leak or a hang (run with -timeout=2).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lang/parse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Includes resolve relative to the name's folder; a folder that does not exist keeps #include from reading
  // the file system beyond what the input names.
  thrifty::lang::ParseResult result = thrifty::lang::parse_string(text, "/nonexistent-fuzz-dir/fuzz.scene");
  (void)result.diagnostics.format_all();
  return 0;
}
