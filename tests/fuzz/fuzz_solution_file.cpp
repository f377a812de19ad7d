// libFuzzer target: any bytes read as a solution file must decode to a solution that passes its own checks or be
// refused with a reason, never a crash, a sanitizer report, a hang or a huge allocation. Every input is tried
// twice: as it is (mostly refused by the checksum) and with its last 8 bytes replaced by the right checksum, so
// the fuzzer reaches the header, length and index checks behind it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/solution_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  (void)thrifty::solver::decode_solution(bytes);
  if (bytes.size() < 8) return 0;
  const std::uint64_t c =
      thrifty::solver::solution_checksum(std::span<const std::uint8_t>(bytes).first(bytes.size() - 8));
  for (int i = 0; i < 8; ++i) bytes[bytes.size() - 8 + i] = static_cast<std::uint8_t>(c >> (8 * i));
  thrifty::solver::DecodedSolution d = thrifty::solver::decode_solution(bytes);
  // A solution that decodes is consistent enough to encode again to the same bytes.
  if (d.ok() && thrifty::solver::encode_solution(d.solution, d.key) != bytes) __builtin_trap();
  return 0;
}
