// POV-Ray's functions and arrays: `function { ... }` values called like macros (x, y, z are the arguments), the
// internal functions functions.inc names, `array[N]` with its initialiser, element access and assignment.
#include <cmath>
#include <functional>
#include <optional>

#include "lang/evaluator.h"

namespace thrifty::lang {
namespace {

/// Most elements of one array, all dimensions together.
constexpr double kMaxArrayElements = double(std::size_t(1) << 24);

// `function { internal("f_sphere") }` (thrifty's functions.inc): the name, or "".
std::string internal_name(const Node& block) {
  const Node& body = *block.children.front();
  if (body.children.size() != 1 || !body.children[0]->is(NodeKind::macro_call)) return "";
  const Node& call = *body.children[0];
  if (call.children.front()->string() != "internal" || call.children.size() != 2) return "";
  if (!call.children[1]->is(NodeKind::string_literal)) return "";
  const std::string& quoted = call.children[1]->string();
  return quoted.size() >= 2 ? quoted.substr(1, quoted.size() - 2) : "";
}

double arg(const std::vector<double>& a, std::size_t i) { return i < a.size() ? a[i] : 0.0; }

// The internal functions thrifty evaluates (the shapes' distance-like functions POV-Ray documents); nullopt for
// the others (patterns and noises), which are accepted but not evaluated.
std::optional<double> internal_value(const std::string& name, const std::vector<double>& a) {
  const double x = arg(a, 0), y = arg(a, 1), z = arg(a, 2);
  if (name == "f_r") return std::sqrt(x * x + y * y + z * z);
  if (name == "f_sphere") return std::sqrt(x * x + y * y + z * z) - arg(a, 3);
  if (name == "f_torus") return std::hypot(std::hypot(x, z) - arg(a, 3), y) - arg(a, 4);
  if (name == "f_ellipsoid") return std::sqrt(x * x * arg(a, 3) * arg(a, 3) + y * y * arg(a, 4) * arg(a, 4) +
                                              z * z * arg(a, 5) * arg(a, 5)) - 1.0;
  if (name == "f_rounded_box") {
    const double r = arg(a, 3);
    const double qx = std::max(std::abs(x) - arg(a, 4) + r, 0.0), qy = std::max(std::abs(y) - arg(a, 5) + r, 0.0),
                 qz = std::max(std::abs(z) - arg(a, 6) + r, 0.0);
    return std::sqrt(qx * qx + qy * qy + qz * qz) - r;
  }
  return std::nullopt;
}

}  // namespace

Value Evaluator::function_literal(const Node& n, const Context& context) {
  auto f = std::make_shared<FunctionValue>();
  for (const auto& child : n.children)
    if (child->is(NodeKind::function_parameter)) f->parameters.push_back(child->string());
    else f->block = child.get();
  if (f->parameters.empty()) f->parameters = {"x", "y", "z"};
  f->file = context.file;
  f->chain = context.chain;
  f->internal = internal_name(*f->block);
  return FunctionRef(f);
}

Value Evaluator::call_function_value(const FunctionValue& f, const std::vector<Value>& args, const Node& call,
                                     const Context& context) {
  std::vector<double> numbers;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (const double* d = std::get_if<double>(&args[i])) numbers.push_back(*d);
    else if (const bool* b = std::get_if<bool>(&args[i])) numbers.push_back(*b ? 1.0 : 0.0);
    else fail(call, context, "a function's arguments are numbers; argument " + std::to_string(i + 1) + " is " +
                                 type_name(args[i]));
  }
  if (!f.internal.empty()) {
    if (std::optional<double> v = internal_value(f.internal, numbers)) return *v;
    fail(call, context, "POV-Ray's internal function '" + f.internal +
                            "' is not evaluated by thrifty (isosurfaces and function patterns that use it are "
                            "accepted and approximated)");
  }
  if (numbers.size() != f.parameters.size())
    fail(call, context, "the function takes " + std::to_string(f.parameters.size()) + " argument" +
                            (f.parameters.size() == 1 ? "" : "s") + ", " + std::to_string(numbers.size()) +
                            " given");
  const Node& body = *f.block->children.front();
  if (body.children.size() != 1 || kind_of(*body.children[0]) != ItemKind::expression)
    fail(call, context, "thrifty evaluates functions of one expression only; this one is a pattern or pigment "
                        "function");
  push_scope();
  for (std::size_t i = 0; i < numbers.size(); ++i) declare(f.parameters[i], numbers[i], true);
  ++function_depth_;
  struct Restore {
    Evaluator& ev;
    ~Restore() {
      --ev.function_depth_;
      ev.pop_scope();
    }
  } restore{*this};
  return evaluate(*body.children[0], Context{f.file, f.chain});
}

std::size_t Evaluator::index_of(const ArrayValue& array, const Node& index, const Context& context) {
  Item item{index.children.front().get(), context};
  const double i = std::floor(number(item, "for the array index"));
  if (!(i >= 0 && i < double(array.items.size())))
    fail(index, context, "array index " + number_text(i) + " is out of range: the array has " +
                             std::to_string(array.items.size()) + " elements (0 to " +
                             std::to_string(array.items.size() - 1) + ")");
  return static_cast<std::size_t>(i);
}

Value Evaluator::index(const Value& array, const Node& index, const Context& context) {
  const ArrayRef* a = std::get_if<ArrayRef>(&array);
  if (!a) fail(index, context, "'[...]' needs an array, found " + type_name(array));
  const std::size_t i = index_of(**a, index, context);
  if (!(*a)->set[i]) fail(index, context, "array element " + std::to_string(i) + " is not set");
  return (*a)->items[i];
}

Value Evaluator::array_literal(const Node& n, const Context& context) {
  std::vector<std::size_t> sizes;
  double total = 1;
  const Node* init = nullptr;
  for (const auto& child : n.children) {
    if (!child->is(NodeKind::array_index)) {
      init = child.get();
      continue;
    }
    Item item{child->children.front().get(), context};
    const double size = number(item, "for the array's size");
    total *= size;
    if (size != std::floor(size) || size < 1 || total > kMaxArrayElements)
      fail(*child, context, "an array's size is a whole number from 1, at most " + number_text(kMaxArrayElements) +
                                " elements in all; found " + number_text(size));
    sizes.push_back(static_cast<std::size_t>(size));
  }
  std::function<ArrayRef(std::size_t)> make = [&](std::size_t level) {
    auto a = std::make_shared<ArrayValue>();
    a->items.assign(sizes[level], Value(0.0));
    a->set.assign(sizes[level], level + 1 < sizes.size());
    if (level + 1 < sizes.size())
      for (Value& v : a->items) v = make(level + 1);
    return a;
  };
  ArrayRef root = make(0);
  // The initialiser: items separated by commas; a nested `{ }` for each further dimension.
  std::function<void(ArrayValue&, const Item&, std::size_t)> fill = [&](ArrayValue& a, const Item& block,
                                                                        std::size_t level) {
    Cursor c(*this, block);
    std::size_t i = 0;
    while (std::optional<Item> item = c.next()) {
      if (kind_of(*item->node) == ItemKind::comma) continue;
      if (i == a.items.size())
        fail(*item, "the initialiser lists more than the " + std::to_string(a.items.size()) +
                        " elements of the array");
      if (level + 1 < sizes.size()) {
        if (kind_of(*item->node) != ItemKind::block)
          fail(*item, "expected '{' for the elements of dimension " + std::to_string(level + 2));
        fill(*std::get<ArrayRef>(a.items[i]), *item, level + 1);
      } else if (kind_of(*item->node) == ItemKind::word) {
        std::optional<Item> object = c.next();
        if (!object || kind_of(*object->node) != ItemKind::block)
          fail(*item, "expected '{' after '" + std::string(word_of(*item)) + "'");
        a.items[i] = read_declared_object(*this, *item, *object);
      } else {
        a.items[i] = evaluate(*item);
      }
      a.set[i++] = true;
    }
  };
  if (init) fill(*root, Item{init, context}, 0);
  return root;
}

void Evaluator::assign_element(const std::string& name, const std::vector<const Node*>& indices, Value value,
                               const Node& at, const Context& context) {
  Value* v = lookup_mutable(name);
  if (!v) fail(at, context, "unknown identifier '" + name + "'" + suggestion(name));
  Value* slot = v;
  for (const Node* index : indices) {
    ArrayRef* a = std::get_if<ArrayRef>(slot);
    if (!a) fail(*index, context, "'[...]' needs an array, found " + type_name(*slot));
    if (a->use_count() > 1) *a = std::make_shared<ArrayValue>(**a);  // copy on write: other values keep theirs
    const std::size_t i = index_of(**a, *index, context);
    (*a)->set[i] = true;
    slot = &(*a)->items[i];
  }
  *slot = std::move(value);
}

Value* Evaluator::lookup_mutable(const std::string& name) {
  return const_cast<Value*>(lookup(name));
}

}  // namespace thrifty::lang
