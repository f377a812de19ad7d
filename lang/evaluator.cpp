// Names, files and locations of the evaluator (expressions are in expressions.cpp).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/evaluator.h"

namespace thrifty::lang {


ItemKind kind_of(const Node& n) {
  if (n.is(NodeKind::word)) return ItemKind::word;
  if (n.is(NodeKind::block)) return ItemKind::block;
  if (n.is(NodeKind::comma)) return ItemKind::comma;
  if (n.is(NodeKind::bracket)) return ItemKind::bracket;
  return ItemKind::expression;
}

std::string_view word_of(const Item& item) {
  return kind_of(*item.node) == ItemKind::word ? item.node->string_view() : std::string_view();
}

Evaluator::Evaluator(const ParseOptions& options, scene::Scene& scene, scene::Diagnostics& diagnostics)
    : options(options), scene(scene), diagnostics(diagnostics),
      stack_base_(static_cast<const char*>(__builtin_frame_address(0))) {
  // The parse runs on the calling thread, whose stack is RLIMIT_STACK (8 MB by default) for the main thread and
  // for threads made with default attributes.
  struct rlimit limit {};
  const bool known = ::getrlimit(RLIMIT_STACK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
  stack_budget_ = known ? std::size_t(limit.rlim_cur / 2) : std::size_t(64) << 20;
}

scene::SourceLocation Evaluator::location(const Node& n, const Context& context) const {
  scene::SourceLocation where;
  where.position = {context.file ? context.file->name : std::string(), line_of(n), column_of(n)};
  if (context.chain) where.chain = *context.chain;
  return where;
}

void Evaluator::fail(const Node& n, const Context& context, std::string message) const {
  throw EvalError{location(n, context), std::move(message), context.file ? context.file->line(line_of(n)) : ""};
}

void Evaluator::fail(const scene::SourceLocation& where, std::string message) const {
  std::string line;
  for (const auto& f : files_)
    if (f->name == where.position.file && where.position.line) line = f->line(where.position.line);
  throw EvalError{where, std::move(message), std::move(line)};
}

void Evaluator::enter(const Node& n, const Context& context) {
  poll();
  const auto* here = static_cast<const char*>(__builtin_frame_address(0));
  ++depth_;
  if (depth_ <= kMaxEvalDepth && std::size_t(stack_base_ - here) <= stack_budget_) return;
  fail(n, context, "nested too deeply: " + std::to_string(depth_) +
                       " levels, counting the macro calls and include files that lead here (at most " +
                       std::to_string(kMaxEvalDepth) + ", and half the stack)");
}

void Evaluator::spend_string_bytes(std::size_t bytes, const Node& n, const Context& context) {
  if ((string_bytes_ += bytes) > kMaxStringBytes)
    fail(n, context, "strings built or copied hold more than " + std::to_string(kMaxStringBytes) +
                         " bytes in all; stopping (a string grown in a loop?)");
}

void Evaluator::spend_macro_call(const Node& n, const Context& context) {
  if (++macro_calls_ > kMaxMacroCalls)
    fail(n, context, "more than " + std::to_string(kMaxMacroCalls) +
                         " macro calls in all; stopping (a macro that calls itself twice?)");
}

void Evaluator::spend_triangles(std::size_t triangles, const Item& at) {
  if ((triangles_built_ += triangles) > kMaxBuiltTriangles)
    fail(at, "objects made or copied hold more than " + std::to_string(kMaxBuiltTriangles) +
                 " triangles in all; stopping (an object doubled in a loop?)");
}

void Evaluator::report(scene::Severity severity, const Node& n, const Context& context, std::string message) {
  if (messages_ > kMaxMessages) return;
  message_bytes_ += message.size();
  if (++messages_ > kMaxMessages || message_bytes_ > kMaxMessageBytes) {
    messages_ = kMaxMessages + 1;
    message = "more than " + std::to_string(kMaxMessages) + " messages or " + std::to_string(kMaxMessageBytes) +
              " bytes of them (#debug, #warning, warnings); the rest are not shown";
    severity = scene::Severity::note;
  }
  diagnostics.items.push_back({severity, location(n, context), std::move(message), context.file->line(line_of(n))});
}

const Value* Evaluator::lookup(const std::string& name) const {
  for (auto scope = locals_.rbegin(); scope != locals_.rend(); ++scope)
    if (auto it = scope->find(name); it != scope->end()) return &it->second;
  auto it = globals_.find(name);
  return it == globals_.end() ? nullptr : &it->second;
}

const Macro* Evaluator::macro(const std::string& name) const {
  auto it = macros_.find(name);
  return it == macros_.end() ? nullptr : &it->second;
}

void Evaluator::declare(const std::string& name, Value value, bool local) {
  if (local && !locals_.empty()) {
    locals_.back()[name] = std::move(value);
    return;
  }
  for (auto scope = locals_.rbegin(); scope != locals_.rend(); ++scope)
    if (auto it = scope->find(name); it != scope->end()) {
      it->second = std::move(value);
      return;
    }
  globals_[name] = std::move(value);
}

bool Evaluator::undefine(const std::string& name) {
  for (auto scope = locals_.rbegin(); scope != locals_.rend(); ++scope)
    if (scope->erase(name)) return true;
  return globals_.erase(name) || macros_.erase(name);
}

void Evaluator::warn_once(const std::string& kind, const Node& n, const Context& context, std::string message) {
  if (warned_.insert(kind).second) report(scene::Severity::warning, n, context, std::move(message));
}

void Evaluator::warn_once(const std::string& kind, const scene::SourceLocation& where, std::string message) {
  if (!warned_.insert(kind).second) return;
  std::string line;
  for (const auto& f : files_)
    if (f->name == where.position.file && where.position.line) line = f->line(where.position.line);
  diagnostics.items.push_back({scene::Severity::warning, where, std::move(message), std::move(line)});
}

std::string Evaluator::suggestion(std::string_view name) const {
  std::string best;
  std::size_t best_distance = name.size() <= 3 ? 2 : 3;
  auto consider = [&](std::string_view candidate) {
    std::size_t d = edit_distance(name, candidate);
    if (d < best_distance && d < name.size()) {
      best_distance = d;
      best = candidate;
    }
  };
  // Declared names first: on a tie they win over the reserved words.
  for (const auto& scope : locals_)
    for (const auto& [n, v] : scope) consider(n);
  for (const auto& [n, v] : globals_) consider(n);
  for (const auto& [n, m] : macros_) consider(n);
  for (std::string_view w : reserved_words()) consider(w);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> Evaluator::find_file(const std::string& name, const Context& context) const {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  fs::path own(name);
  if (own.is_absolute()) {
    candidates.push_back(own);
  } else {
    fs::path folder = context.file ? fs::path(context.file->name).parent_path() : fs::path();
    candidates.push_back(folder / own);
    for (const std::string& dir : options.include_dirs) candidates.push_back(fs::path(dir) / own);
    // Then thrifty's own standard includes, then an installed POV-Ray's include folder, as POV-Ray's library
    // path finds them.
    for (const char* dir : {THRIFTY_STANDARD_INCLUDE_DIR, "/usr/share/povray-3.7/include", "/usr/share/povray/include",
                            "/usr/local/share/povray-3.7/include"})
      candidates.push_back(fs::path(dir) / own);
  }
  std::error_code ec;
  for (const fs::path& c : candidates)
    if (fs::exists(c, ec)) return c.lexically_normal().string();
  return std::nullopt;
}

namespace {

// What a file that is neither regular nor a pipe is, for the message.
const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a folder";
  if (S_ISCHR(mode)) return "it is a character device, not a regular file or a pipe";
  if (S_ISBLK(mode)) return "it is a block device, not a regular file or a pipe";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file or a pipe";
  return "it is not a regular file or a pipe";
}

}  // namespace

std::optional<std::string> read_source_text(const std::string& path, std::string& text,
                                            const scene::Progress* progress) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::string(std::strerror(errno));
  struct stat info {};
  std::optional<std::string> why;
  if (::fstat(fd, &info) != 0) why = std::strerror(errno);
  else if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode)) why = file_kind(info.st_mode);
  else if (S_ISREG(info.st_mode) && std::uint64_t(info.st_size) > kMaxSourceBytes) why = "";
  text.clear();
  char buffer[1 << 16];
  while (!why) {
    if (progress && progress->cancelled()) why = "interrupted";
    else if (const ssize_t n = ::read(fd, buffer, sizeof buffer); n > 0) text.append(buffer, std::size_t(n));
    else if (n == 0) break;
    else if (errno != EINTR) why = std::strerror(errno);
    if (text.size() > kMaxSourceBytes) why = "";
  }
  ::close(fd);
  // A UTF-8 byte-order mark (some Windows editors write one) is not part of the text.
  if (!why && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  if (why && why->empty())
    why = "it is larger than " + std::to_string(kMaxSourceBytes) + " bytes, the most thrifty reads from one file";
  return why;
}

const SourceFile* Evaluator::load_include(const std::string& name, const Node& at, const Context& context) {
  std::optional<std::string> path = find_file(name, context);
  if (!path) {
    fail(at, context, "cannot find include file '" + name + "' (searched the including file's folder" +
                          (options.include_dirs.empty() ? "" : ", the -I folders") +
                          ", thrifty's standard includes and POV-Ray's include folder)");
  }
  for (const auto& f : files_)
    if (f->name == *path) return f.get();
  std::string text;
  if (std::optional<std::string> why = read_source_text(*path, text, options.progress)) {
    if (options.progress && options.progress->cancelled()) throw Interrupted{};
    fail(at, context, "cannot read include file '" + *path + "': " + *why);
  }
  scene::SourceFrame frame{scene::SourceFrame::Kind::included_from, location(at, context).position, {}};
  auto chain = std::make_shared<std::vector<scene::SourceFrame>>();
  chain->push_back(frame);
  if (context.chain) chain->insert(chain->end(), context.chain->begin(), context.chain->end());
  return add_file(*path, std::move(text), chain);
}

const SourceFile* Evaluator::add_file(std::string name, std::string text, Chain chain) {
  SourceFile copy;
  copy.text = text;
  SourceError error;
  std::unique_ptr<SourceFile> file = parse_source(name, std::move(text), error, options.progress);
  if (!file && error.interrupted) throw Interrupted{};
  if (!file) {
    scene::SourceLocation where{{name, error.line, error.column}, chain ? *chain : std::vector<scene::SourceFrame>{}};
    throw EvalError{where, error.message, copy.line(error.line)};
  }
  files_.push_back(std::move(file));
  return files_.back().get();
}

Value Evaluator::evaluate_define(const std::string& name, const std::string& text) {
  SourceError error;
  std::unique_ptr<SourceFile> file = parse_define("-D " + name, text, error);
  if (!file) throw EvalError{{{"-D " + name, error.line, error.column}, {}}, error.message, text};
  files_.push_back(std::move(file));
  const SourceFile* f = files_.back().get();
  return evaluate(f->body(), Context{f, nullptr});
}

}  // namespace thrifty::lang
