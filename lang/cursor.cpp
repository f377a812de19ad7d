// The item stream: directives are carried out and macro calls expanded as the items are read, so they may
// stand between any two items (POV-Ray reads them the same way).
#include <cmath>

#include "lang/evaluator.h"

namespace thrifty::lang {
namespace {


bool is_directive(const Node& n) {
  return n.is(NodeKind::declare) || n.is(NodeKind::include) || n.is(NodeKind::if_directive) ||
         n.is(NodeKind::while_directive) || n.is(NodeKind::for_directive) || n.is(NodeKind::macro_directive) ||
         n.is(NodeKind::message_directive) || n.is(NodeKind::version_directive) ||
         n.is(NodeKind::file_directive) || n.is(NodeKind::read_directive) ||
         n.is(NodeKind::ifdef_directive) || n.is(NodeKind::ifndef_directive) || n.is(NodeKind::undef_directive) ||
         n.is(NodeKind::switch_directive) || n.is(NodeKind::break_directive) || n.is(NodeKind::default_directive);
}

Chain push_frame(const Chain& chain, scene::SourceFrame frame) {
  auto out = std::make_shared<std::vector<scene::SourceFrame>>();
  out->push_back(std::move(frame));
  if (chain) out->insert(out->end(), chain->begin(), chain->end());
  return out;
}

scene::SourceLocation block_end(const Evaluator& ev, const Item& block) {
  return ev.location(*block.node->children.back(), block.context);
}

}  // namespace

Cursor::Cursor(Evaluator& ev, const Node& body, Context context, scene::SourceLocation end)
    : ev_(ev), end_(std::move(end)) {
  push(body, std::move(context), false);
}

Cursor::Cursor(Evaluator& ev, const Item& block) : ev_(ev), end_(block_end(ev, block)) {
  push(*block.node->children.front(), block.context, false);
}

Cursor::Cursor(Evaluator& ev, scene::SourceLocation end) : ev_(ev), end_(std::move(end)) {}

Cursor::~Cursor() {
  while (!frames_.empty()) pop();
}

void Cursor::push(const Node& body, Context context, bool scope, Loop loop, const Node* loop_node) {
  if (scope) ev_.push_scope();
  Frame f;
  f.items = &body.children;
  f.context = std::move(context);
  f.scope = scope;
  f.loop = loop;
  f.loop_node = loop_node;
  frames_.push_back(std::move(f));
}

void Cursor::pop() {
  if (frames_.back().scope) ev_.pop_scope();
  frames_.pop_back();
}

const Item* Cursor::peek() {
  if (!peeked_) peeked_ = next();
  return peeked_ ? &*peeked_ : nullptr;
}

std::optional<Item> Cursor::next() {
  if (peeked_) {
    std::optional<Item> out = std::move(peeked_);
    peeked_.reset();
    return out;
  }
  while (!frames_.empty()) {
    ev_.poll();
    Frame& f = frames_.back();
    if (f.index == f.items->size()) {
      if (!repeat(f)) pop();
      continue;
    }
    const Node& n = *(*f.items)[f.index++];
    Context context = f.context;
    if (is_directive(n)) {
      directive(n, context);
    } else if (n.is(NodeKind::macro_call) && ev_.macro(n.children.front()->string())) {
      push_macro(n, context);
    } else {
      return Item{&n, std::move(context)};
    }
  }
  return std::nullopt;
}

// A loop body has run once: decide whether it runs again.
bool Cursor::repeat(Frame& f) {
  if (f.loop == Loop::none) return false;
  if (++f.rounds >= kMaxLoopRounds)
    ev_.fail(*f.loop_node, f.context,
             "loop ran " + std::to_string(kMaxLoopRounds) + " times; stopping (is its condition ever false?)");
  if (!ev_.spend_loop_round())
    ev_.fail(*f.loop_node, f.context,
             "loops ran " + std::to_string(kMaxTotalLoopRounds) + " rounds in all; stopping (nested loops too large?)");
  if (f.loop == Loop::while_loop) {
    const Node& condition = *f.loop_node->children.front();
    if (!ev_.truth(ev_.evaluate(condition, f.context), condition, f.context)) return false;
  } else {
    const Value* v = ev_.lookup(f.variable);
    const double* current = v ? std::get_if<double>(v) : nullptr;
    if (!current) ev_.fail(*f.loop_node, f.context, "the #for variable '" + f.variable + "' is no longer a number");
    double next = *current + f.step;
    double slack = std::abs(f.step) * 1e-9;
    if (f.step > 0 ? next > f.last + slack : next < f.last - slack) return false;
    ev_.declare(f.variable, next, true);
  }
  f.index = 0;
  return true;
}

void Cursor::directive(const Node& n, const Context& context) {
  if (n.is(NodeKind::declare)) return declare(n, context);
  if (n.is(NodeKind::include)) return include(n, context);
  if (n.is(NodeKind::if_directive)) return if_directive(n, context);
  if (n.is(NodeKind::for_directive)) return for_directive(n, context);
  if (n.is(NodeKind::message_directive)) return message(n, context);
  if (n.is(NodeKind::file_directive))  // #fopen, #write, #fclose: POV-Ray scenes that write HTML or data
    return ev_.warn_once("file output", n, context,
                         "#fopen, #write and #fclose are ignored: thrifty writes no files from a scene (reported once)");
  if (n.is(NodeKind::read_directive)) ev_.fail(n, context, "#read is not supported: thrifty reads no data files");
  if (n.is(NodeKind::ifdef_directive) || n.is(NodeKind::ifndef_directive)) return if_directive(n, context);
  if (n.is(NodeKind::switch_directive)) return switch_directive(n, context);
  if (n.is(NodeKind::break_directive)) return break_directive(n, context);
  if (n.is(NodeKind::version_directive)) {
    Item value{n.children.front().get(), context};
    ev_.set_version(ev_.number(value, "after #version"));
    return;
  }
  if (n.is(NodeKind::undef_directive)) {
    const std::string& name = n.children.front()->string();
    if (!ev_.undefine(name))
      ev_.report(scene::Severity::warning, n, context, "#undef of '" + name + "', which is not declared");
    return;
  }
  if (n.is(NodeKind::default_directive)) return read_default(ev_, Item{n.children.front().get(), context});
  if (n.is(NodeKind::while_directive)) {
    const Node& condition = *n.children.front();
    if (ev_.truth(ev_.evaluate(condition, context), condition, context))
      push(*n.children.back(), context, false, Loop::while_loop, &n);
    return;
  }
  // #macro Name(parameters) body #end
  Macro m{&n, context.file, {}};
  for (std::size_t i = 1; i + 1 < n.children.size(); ++i) {
    std::string p = n.children[i]->string();
    for (const std::string& q : m.parameters)
      if (q == p) ev_.fail(*n.children[i], context, "parameter '" + p + "' is named twice");
    m.parameters.push_back(p);
  }
  ev_.define_macro(n.children.front()->string(), std::move(m));
}

void Cursor::declare(const Node& n, const Context& context) {
  bool local = n.children[0]->is(NodeKind::hash_local);
  std::string name = n.children[1]->string();
  const Node& value = *n.children.back();
  std::vector<const Node*> indices;  // #declare A[i][j] = ...
  for (std::size_t i = 2; i + 1 < n.children.size(); ++i) indices.push_back(n.children[i].get());
  if (value.is(NodeKind::declared_object)) {
    Item word{value.children[0].get(), context};
    Item block{value.children[1].get(), context};
    Value v = read_declared_object(ev_, word, block);
    if (value.children.size() > 2)
      ev_.warn_once("layered texture", *value.children[2], context,
                    "a layered texture shows its first (bottom) layer only: thrifty draws no transparency "
                    "(reported once)");
    if (auto* m = std::get_if<MaterialRef>(&v); m && (*m)->material.name.empty()) {
      auto named = std::make_shared<MaterialValue>(**m);
      named->material.name = name;
      v = MaterialRef(named);
    }
    if (auto* p = std::get_if<PigmentRef>(&v)) {
      auto named = std::make_shared<PigmentValue>(**p);
      named->name = name;
      v = PigmentRef(named);
    } else if (auto* t = std::get_if<TextureRef>(&v)) {
      auto named = std::make_shared<TextureValue>(**t);
      named->name = name;
      v = TextureRef(named);
    } else if (auto* f = std::get_if<FinishRef>(&v)) {
      auto named = std::make_shared<FinishValue>(**f);
      named->name = name;
      v = FinishRef(named);
    }
    if (!indices.empty()) return ev_.assign_element(name, indices, std::move(v), n, context);
    ev_.declare(name, std::move(v), local);
    return;
  }
  if (value.is(NodeKind::macro_call) && !ev_.macro(value.children.front()->string()) &&
      !ev_.lookup(value.children.front()->string()) && !is_pov_builtin(value.children.front()->string()))
    ev_.fail(value, context, "unknown macro '" + value.children.front()->string() + "'" +
                                 ev_.suggestion(value.children.front()->string()));
  if (!indices.empty()) return ev_.assign_element(name, indices, ev_.evaluate(value, context), n, context);
  ev_.declare(name, ev_.evaluate(value, context), local);
}

void Cursor::include(const Node& n, const Context& context) {
  Item name_item{n.children.front().get(), context};
  std::string name = ev_.string(name_item, "after #include (a file name)");
  if (context.chain && context.chain->size() >= kMaxNesting)
    ev_.fail(n, context, "includes nested deeper than " + std::to_string(kMaxNesting) +
                             " files (does a file include itself?)");
  const SourceFile* file = ev_.load_include(name, n, context);
  scene::SourceFrame frame{scene::SourceFrame::Kind::included_from,
                           ev_.location(n, context).position, {}};
  push(file->body(), Context{file, push_frame(context.chain, std::move(frame))}, true);
}

// #if (c) body [#elseif (c) body]... [#else body] #end: children are condition, body, branches. #ifdef (Name)
// and #ifndef (Name) have the name in place of the condition.
// `#ifdef (A[I][J])`: the array element exists and is set.
bool Cursor::element_defined(const Node& n, const Context& context) {
  const Value* v = ev_.lookup(n.children[0]->string());
  for (std::size_t i = 1; v && i < n.children.size(); ++i) {
    const ArrayRef* a = std::get_if<ArrayRef>(v);
    if (!a) return false;
    Item index{n.children[i]->children.front().get(), context};
    const double k = std::floor(ev_.number(index, "for the array index"));
    if (!(k >= 0 && k < double((*a)->items.size())) || !(*a)->set[std::size_t(k)]) return false;
    v = &(*a)->items[std::size_t(k)];
  }
  return v != nullptr;
}

void Cursor::if_directive(const Node& n, const Context& context) {
  const Node& condition = *n.children[0];
  bool taken;
  if (n.is(NodeKind::if_directive)) {
    taken = ev_.truth(ev_.evaluate(condition, context), condition, context);
  } else {
    const bool defined = condition.is(NodeKind::postfix) ? element_defined(condition, context)
                                                         : ev_.lookup(condition.string()) || ev_.macro(condition.string());
    taken = defined == n.is(NodeKind::ifdef_directive);
  }
  if (taken) return push(*n.children[1], context, false);
  for (std::size_t i = 2; i < n.children.size(); ++i) {
    const Node& branch = *n.children[i];
    if (branch.is(NodeKind::else_branch)) return push(*branch.children.front(), context, false);
    const Node& c = *branch.children.front();
    if (ev_.truth(ev_.evaluate(c, context), c, context)) return push(*branch.children.back(), context, false);
  }
}

// #for (Name, start, end [, step]) body #end: end inclusive, as POV-Ray 3.7.
void Cursor::for_directive(const Node& n, const Context& context) {
  std::string variable = n.children[0]->string();
  Item start{n.children[1].get(), context};
  Item last{n.children[2].get(), context};
  double first = ev_.number(start, "for the #for start");
  double end = ev_.number(last, "for the #for end");
  double step = 1;
  if (n.children.size() == 5) {
    Item step_item{n.children[3].get(), context};
    step = ev_.number(step_item, "for the #for step");
    if (step == 0) ev_.fail(step_item, "the #for step must not be 0");
  }
  ev_.declare(variable, first, true);
  if (step > 0 ? first > end : first < end) return;
  push(*n.children.back(), context, false, Loop::for_loop, &n);
  Frame& f = frames_.back();
  f.variable = variable;
  f.last = end;
  f.step = step;
}

// #switch (v) [#case (c) | #range (lo, hi)] body ... [#else body] #end: runs from the first clause that matches
// (or #else) until a #break, falling through the later clauses as POV-Ray does. Their bodies are pushed last first.
void Cursor::switch_directive(const Node& n, const Context& context) {
  Item value_item{n.children[0].get(), context};
  const double value = ev_.number(value_item, "for the #switch value");
  std::size_t first = n.children.size();
  for (std::size_t i = 1; i < n.children.size() && first == n.children.size(); ++i) {
    const Node& clause = *n.children[i];
    if (clause.is(NodeKind::else_branch)) {
      first = i;
    } else if (clause.is(NodeKind::case_clause)) {
      Item c{clause.children[0].get(), context};
      if (std::abs(ev_.number(c, "for the #case value") - value) <= 1e-10) first = i;
    } else {
      Item lo{clause.children[0].get(), context}, hi{clause.children[1].get(), context};
      const double low = ev_.number(lo, "for the #range low end"), high = ev_.number(hi, "for the #range high end");
      if (low <= value && value <= high) first = i;
    }
  }
  const std::uint64_t id = ++switch_serial_;
  for (std::size_t i = n.children.size(); i-- > first;) {
    push(*n.children[i]->children.back(), context, false);
    frames_.back().switch_id = id;
  }
}

// #break leaves the innermost #switch (all of its clauses) or #while / #for loop of this item list.
void Cursor::break_directive(const Node& n, const Context& context) {
  for (std::size_t k = frames_.size(); k-- > 0;) {
    if (const std::uint64_t id = frames_[k].switch_id) {
      std::size_t lowest = k;
      while (lowest > 0 && frames_[lowest - 1].switch_id == id) --lowest;
      while (frames_.size() > lowest) pop();
      return;
    }
    if (frames_[k].loop != Loop::none) {
      while (frames_.size() > k) pop();
      return;
    }
  }
  ev_.fail(n, context, "#break outside a #switch, #while or #for");
}

void Cursor::message(const Node& n, const Context& context) {
  const Node& kind = *n.children[0];
  std::string text = value_text(ev_.evaluate(*n.children[1], context));
  if (kind.is(NodeKind::hash_error)) ev_.fail(n, context, text);
  ev_.report(kind.is(NodeKind::hash_debug) ? scene::Severity::note : scene::Severity::warning, n, context, text);
}

void Cursor::expand_declared(const std::string& kind) {
  const Item* first = peek();
  if (!first || !first->node->is(NodeKind::identifier)) return;
  const Value* v = ev_.lookup(first->node->string());
  const BlockValue* b = v ? std::get_if<BlockValue>(v) : nullptr;
  if (!b || b->kind != kind) return;
  const BlockValue block = *b;
  next();
  push_block(Item{block.block, Context{block.file, block.chain}});
}

void Cursor::push_macro(const Node& call, const Context& context) {
  std::string name = call.children.front()->string();
  const Macro* m = ev_.macro(name);
  ev_.spend_macro_call(call, context);
  std::vector<Value> args;
  for (std::size_t i = 1; i < call.children.size(); ++i) args.push_back(ev_.evaluate(*call.children[i], context));
  if (args.size() != m->parameters.size())
    ev_.fail(call, context, "macro '" + name + "' takes " + std::to_string(m->parameters.size()) +
                                " argument" + (m->parameters.size() == 1 ? "" : "s") + ", " +
                                std::to_string(args.size()) + " given");
  if (context.chain && context.chain->size() >= kMaxNesting)
    ev_.fail(call, context, "macro calls nested deeper than " + std::to_string(kMaxNesting) +
                                " (does '" + name + "' call itself without end?)");
  scene::SourceFrame frame{scene::SourceFrame::Kind::macro_call, ev_.location(call, context).position, name};
  Context inner{m->file, push_frame(context.chain, std::move(frame))};
  push(*m->node->children.back(), std::move(inner), true);
  for (std::size_t i = 0; i < args.size(); ++i) ev_.declare(m->parameters[i], std::move(args[i]), true);
}

}  // namespace thrifty::lang
