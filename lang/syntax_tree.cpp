#include "lang/syntax_tree.h"

namespace thrifty::lang {

std::string SourceFile::line(std::uint32_t number) const {
  std::size_t start = 0;
  for (std::uint32_t i = 1; i < number; ++i) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t stop = text.find('\n', start);
  std::string out = text.substr(start, stop == std::string::npos ? std::string::npos : stop - start);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return out;
}

}  // namespace thrifty::lang
