#include "lang/scene/diagnostic.h"

#include <fstream>

namespace thrifty::scene {
namespace {

std::string read_line(const std::string& file, std::uint32_t line) {
  std::ifstream in(file);
  std::string text;
  for (std::uint32_t i = 0; i < line && std::getline(in, text); ++i) {
  }
  return in ? text : std::string();
}

std::string position_prefix(const SourcePosition& p) {
  if (p.line == 0) return p.file.empty() ? std::string("thrifty: ") : p.file + ": ";
  return p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": ";
}

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "error";
}

// The caret sits under the column; tabs in the source line are kept so the caret lines up in a terminal.
std::string caret_line(const std::string& source, std::uint32_t column) {
  std::string pad;
  for (std::uint32_t i = 1; i < column && i - 1 < source.size(); ++i) pad += source[i - 1] == '\t' ? '\t' : ' ';
  return pad + "^";
}

}  // namespace

std::string format(const Diagnostic& d) {
  const SourcePosition& p = d.location.position;
  std::string out = position_prefix(p) + severity_word(d.severity) + ": " + d.message + "\n";
  if (p.line != 0) {
    std::string source = d.source_line.empty() ? read_line(p.file, p.line) : d.source_line;
    if (!source.empty() || p.column == 1) out += "  " + source + "\n  " + caret_line(source, p.column) + "\n";
  }
  for (const SourceFrame& f : d.location.chain) {
    const char* what = f.kind == SourceFrame::Kind::included_from ? "included from here" : nullptr;
    std::string text = what ? what : "in macro '" + f.macro + "' called from here";
    out += position_prefix(f.position) + "note: " + text + "\n";
  }
  return out;
}

void Diagnostics::error(const SourceLocation& where, std::string message) {
  items.push_back({Severity::error, where, std::move(message), {}});
}

void Diagnostics::warning(const SourceLocation& where, std::string message) {
  items.push_back({Severity::warning, where, std::move(message), {}});
}

bool Diagnostics::has_errors() const {
  for (const Diagnostic& d : items)
    if (d.severity == Severity::error) return true;
  return false;
}

std::string Diagnostics::format_all() const {
  std::string out;
  for (const Diagnostic& d : items) out += format(d);
  return out;
}

}  // namespace thrifty::scene
