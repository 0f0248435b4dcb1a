// xacro files expanded into URDF (io/xacro.hpp): the walk of the document, element by element,
// as ROS xacro's eval_all does it in-order (xacro/__init__.py, noetic): properties, macros and
// their calls, includes, conditions, blocks; every other element is copied with its attributes
// evaluated. Text is evaluated in xacro_text.cpp.
#include <algorithm>
#include <eldyn/error.hpp>
#include <eldyn/io/xacro.hpp>
#include <filesystem>

#include "file.hpp"
#include "xacro_expander.hpp"
#include "xacro_python.hpp"

namespace eldyn {
namespace detail::xacro {
namespace {

// The deepest nesting of elements, macro calls, includes and lazy properties together.
constexpr int kMaxDepth = 250;
// The most nodes one expansion visits (the PR2 of xacro's own tests, one of the largest
// published descriptions, visits 4 300), and the largest text it writes.
constexpr long kMaxSteps = 200'000;
constexpr size_t kMaxBytes = size_t{64} << 20;

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// A Python identifier that is not a keyword: the names properties may have.
bool is_identifier(const std::string& s) {
  static const char* const keywords[] = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  for (const char* k : keywords)
    if (s == k) return false;
  return true;
}

// A property holding `v` (a string read as xacro reads literals), as a macro's parameters are
Property valued(const Value& v) {
  Property p;
  p.value = v.type == Value::Type::string ? literal(v.s) : v;
  return p;
}

// The attribute `name` of a xacro element, which it must have.
const XAttribute& required(const XNode& in, const char* name) {
  if (const XAttribute* a = in.attribute(name)) return *a;
  throw XacroError(in.name + " needs the attribute '" + name + "'");
}

// --- macro parameters (xacro's parse_macro_arg) ---

bool blank(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// the default after "p:=" at s[k]: ${...} or $(...) up to a blank, else words of quoted parts
// and unquoted runs up to a blank (an empty default is none)
std::string default_text(const std::string& s, size_t& k) {
  for (const char* open : {"${", "$("}) {
    if (s.compare(k, 2, open) != 0) continue;
    const size_t close = s.find(open[1] == '{' ? '}' : ')', k);
    if (close != std::string::npos && (close + 1 == s.size() || blank(s[close + 1]))) {
      const std::string d = s.substr(k, close + 1 - k);
      k = close + 1;
      return d;
    }
  }
  const size_t b = k;
  while (k < s.size() && !blank(s[k])) {
    if (s[k] == '\'' || s[k] == '"') {
      const size_t close = s.find(s[k], k + 1);
      if (close == std::string::npos) break;  // an unclosed quote ends the default
      k = close + 1;
    } else {
      ++k;
    }
  }
  return s.substr(b, k - b);
}

// one parameter spec of a macro's params at s[k]: name, name:=default, name:=^, name:=^|default
// (= for := too), *block, **content
Param parse_param(const std::string& s, size_t& k) {
  while (k < s.size() && blank(s[k])) ++k;
  const size_t b = k;
  size_t e = k;
  while (e < s.size() && !blank(s[e]) && s[e] != ':' && s[e] != '=') ++e;
  size_t d = e;
  while (d < s.size() && blank(s[d])) ++d;
  Param p;
  const size_t eq = s.compare(d, 2, ":=") == 0 ? 2 : (d < s.size() && s[d] == '=') ? 1 : 0;
  if (e > b && eq) {
    p.name = s.substr(b, e - b);
    p.has_default = true;
    for (k = d + eq; k < s.size() && blank(s[k]);) ++k;
    if (k < s.size() && s[k] == '^') {
      p.forward = true;
      k += s.compare(k, 2, "^|") == 0 ? 2 : 1;
    }
    const std::string text = default_text(s, k);
    if (!text.empty()) p.default_text = text;
  } else {
    for (k = b; k < s.size() && !blank(s[k]);) ++k;  // no default: the first word
    p.name = s.substr(b, k - b);
  }
  p.content_only = starts_with(p.name, "**");
  p.block = p.content_only || starts_with(p.name, "*");
  if (p.block && p.has_default) throw XacroError("block parameter " + p.name + " has a default");
  return p;
}

std::vector<Param> parse_params(const std::string& s) {
  std::vector<Param> params;
  for (size_t k = 0; k < s.size();) {
    while (k < s.size() && blank(s[k])) ++k;
    if (k < s.size()) params.push_back(parse_param(s, k));
  }
  return params;
}

// The macro `name` ("m" or "ns.m") seen from `macros`, with the macros and the scope its body
// sees (a namespace's for ns.m).
struct Found {
  std::shared_ptr<const Macro> macro;
  Macros* macros = nullptr;
  std::shared_ptr<Scope> scope;
};

std::shared_ptr<const Macro> in_chain(Macros* t, const std::string& name) {
  for (; t; t = t->parent)
    if (auto it = t->macros.find(name); it != t->macros.end()) return it->second;
  return nullptr;
}

Found resolve(const std::string& name, Frame& f) {
  if (auto m = in_chain(f.macros, name)) return {m, f.macros, f.scope};
  // ns1.ns2.m: through the include namespaces of macros and of properties alike
  Found found{nullptr, f.macros, f.scope};
  size_t b = 0;
  for (size_t dot; (dot = name.find('.', b)) != std::string::npos; b = dot + 1) {
    const std::string ns = name.substr(b, dot - b);
    Macros* table = nullptr;
    for (Macros* t = found.macros; t && !table; t = t->parent)
      if (auto it = t->spaces.find(ns); it != t->spaces.end()) table = it->second.get();
    const std::optional<Value> space = f.scope->expander.lookup(*found.scope, ns);
    if (!table || !space || space->type != Value::Type::space) return {};
    found.macros = table;
    found.scope = std::static_pointer_cast<Scope>(space->space);
  }
  if (b == 0) return {};
  found.macro = in_chain(found.macros, name.substr(b));
  return found;
}

// The block `name` of a macro's parameters or block properties: **name (content) first, as
// xacro looks
const Block* find_block(Scope* s, const std::string& name) {
  for (const char* stars : {"**", "*"})
    for (Scope* p = s; p; p = p->parent.get())
      if (auto it = p->blocks.find(stars + name); it != p->blocks.end()) return &it->second;
  return nullptr;
}

// `name` is a property in `s` or above it, or a built-in (not evaluated, as xacro's `in`)
bool defined(Scope& s, const std::string& name) {
  for (Scope* p = &s; p; p = p->parent.get())
    if (p->properties.count(name)) return true;
  return builtin(name).has_value();
}

}  // namespace

std::optional<Value> Scope::find(const std::string& name) {
  return expander.lookup(*this, name);
}

Deeper::Deeper(Expander& x, const std::string& what, const std::string& hint) : x_(x) {
  if (++x_.depth_ > kMaxDepth) {
    --x_.depth_;
    throw XacroError(what + " nested deeper than " + std::to_string(kMaxDepth) + " levels" + hint);
  }
}

Expander::Expander(const XacroOptions& options, std::string top_file)
    : options_(options), args_(options.args), top_(std::move(top_file)) {
  files_.push_back(top_);
}

Expander::~Expander() {
  // a namespace is held by a property of its parent scope and holds that parent: break the
  // cycles at both ends
  for (const auto& s : spaces_) {
    s->properties.clear();
    s->parent.reset();
  }
}

std::string Expander::where(const XNode& node, int line) {
  return (node.file ? *node.file : std::string("?")) + ":" +
         std::to_string(line ? line : node.line);
}

std::string Expander::inside(const Frame& f) const {
  if (!f.macro || !f.call) return "";
  return " (in macro '" + f.macro->name + "' called at " + where(*f.call) + ")";
}

// how to read a file with a construct eldyn does not: ROS's xacro expands it
std::string Expander::hint() const {
  namespace fs = std::filesystem;
  const fs::path top(top_);
  const bool file = top.extension() == ".xacro";
  const std::string urdf = file ? top.stem().replace_extension(".urdf").string() : "FILE.urdf";
  return "; eldyn reads a subset of xacro: expand the file with ROS's xacro (xacro " +
         (file ? top_ : std::string("FILE.xacro")) + " > " + urdf + ") and load the URDF";
}

void Expander::fail(const Frame& f, const XNode& node, int line, const XacroError& e) const {
  const bool unsupported = dynamic_cast<const Unsupported*>(&e) != nullptr;
  throw ModelError(where(node, line) + ": " + e.what() + inside(f) + (unsupported ? hint() : ""));
}

void Expander::account(size_t bytes) {
  bytes_ += bytes;
  if (bytes_ > kMaxBytes) throw XacroError("the expanded URDF is larger than 64 MiB");
}

std::string Expander::run(const std::string& text) {
  const std::shared_ptr<XNode> root = parse_xml(text, top_);
  auto scope = std::make_shared<Scope>(*this, nullptr, false);
  Macros macros;
  Frame f{scope, &macros};
  XNode out;
  out.name = root->name;
  out.file = root->file;
  out.line = root->line;
  try {
    if (starts_with(root->name, "xacro:")) throw XacroError("the root element is " + root->name);
    // the root's attributes; xacro:targetNamespace becomes the default namespace
    for (const XAttribute& a : root->attributes) {
      if (a.name == "xacro:targetNamespace") out.set("xmlns", str_at(a.value, f, *root, a.line));
      if (starts_with(a.name, "xacro:") || a.name == "xmlns:xacro") continue;
      out.set(a.name, str_at(a.value, f, *root, a.line), a.line);
    }
  } catch (const XacroError& e) {
    fail(f, *root, 0, e);
  }
  children(*root, out, f);
  return print_xml(out);
}

void Expander::children(const XNode& in, XNode& out, Frame& f) {
  for (const std::shared_ptr<XNode>& c : in.children) node(c, out, f);
}

void Expander::node(const std::shared_ptr<XNode>& in, XNode& out, Frame& f) {
  try {
    if (++steps_ > kMaxSteps)
      throw XacroError("the expansion visits more than " + std::to_string(kMaxSteps) +
                       " nodes (macros that multiply without end?)");
    dispatch(in, out, f);
  } catch (const XacroError& e) {
    fail(f, *in, 0, e);
  }
}

// one node: text is evaluated, a xacro element does its work, any other element is copied
void Expander::dispatch(const std::shared_ptr<XNode>& in, XNode& out, Frame& f) {
  if (in->kind != XNode::Kind::element) {
    auto copy = std::make_shared<XNode>(*in);
    if (in->kind == XNode::Kind::text && !in->cdata) copy->name = str_at(in->name, f, *in);
    account(copy->name.size());
    out.children.push_back(std::move(copy));
    return;
  }
  const std::string& tag = in->name;
  if (!starts_with(tag, "xacro:")) return element(*in, out, f);
  const std::string what = tag.substr(6);
  if (what == "property") return property(in, f);
  if (what == "macro") return macro(in, f);
  if (what == "include") return include(*in, out, f);
  if (what == "insert_block") return insert_block(*in, out, f);
  if (what == "if" || what == "unless") return condition(*in, out, f);
  if (what == "arg") {
    const std::string name = required(*in, "name").value;
    const XAttribute& d = required(*in, "default");
    if (!args_.count(name)) args_[name] = str_at(d.value, f, *in, d.line);
    return;
  }
  if (what == "attribute") {
    const XAttribute &n = required(*in, "name"), &v = required(*in, "value");
    const std::string name = str_at(n.value, f, *in, n.line);
    if (name.empty()) throw XacroError("xacro:attribute: empty name");
    out.set(name, str_at(v.value, f, *in, v.line), v.line);
    return;
  }
  if (what == "element") {
    // the same element under the evaluated name, processed again
    const XAttribute& n = required(*in, "xacro:name");
    auto renamed = std::make_shared<XNode>(*in);
    renamed->name = str_at(n.value, f, *in, n.line);
    if (renamed->name.empty()) throw XacroError("xacro:element: empty name");
    std::erase_if(renamed->attributes, [](const XAttribute& a) { return a.name == "xacro:name"; });
    const Deeper deeper(*this, "xacro:element");
    return dispatch(renamed, out, f);
  }
  if (what == "call") {
    const XAttribute& m = required(*in, "macro");
    XNode without = *in;
    std::erase_if(without.attributes, [](const XAttribute& a) { return a.name == "macro"; });
    return call(without, str_at(m.value, f, *in, m.line), out, f);
  }
  call(*in, what, out, f);
}

// an ordinary element: attributes evaluated (xacro:* and xmlns:xacro dropped), children walked
void Expander::element(const XNode& in, XNode& out, Frame& f) {
  const Deeper deeper(*this, "elements");
  auto copy = std::make_shared<XNode>();
  copy->name = in.name;
  copy->file = in.file;
  copy->line = in.line;
  account(in.name.size());
  for (const XAttribute& a : in.attributes) {
    if (starts_with(a.name, "xacro:") || a.name == "xmlns:xacro") continue;
    copy->attributes.push_back({a.name, str_at(a.value, f, in, a.line), a.line});
    account(a.name.size() + copy->attributes.back().value.size());
  }
  children(in, *copy, f);
  out.children.push_back(std::move(copy));
}

void Expander::insert_block(const XNode& in, XNode& out, Frame& f) {
  const std::string name = required(in, "name").value;
  const Block* block = find_block(f.scope.get(), name);
  if (!block) throw XacroError("xacro:insert_block: no block '" + name + "' in scope");
  // the block is walked again where it is inserted, as xacro evaluates its copy
  const Deeper deeper(*this, "blocks");
  const std::shared_ptr<const XNode> node = block->node;  // the block may be redefined inside
  if (block->content_only) return children(*node, out, f);
  this->node(std::const_pointer_cast<XNode>(node), out, f);
}

void Expander::condition(const XNode& in, XNode& out, Frame& f) {
  const XAttribute& v = required(in, "value");
  const Value c = eval_at(v.value, f, in, v.line);
  const std::optional<bool> keep = condition_value(c);
  if (!keep)
    throw XacroError(in.name + ": value=\"" + v.value + "\" is " + to_repr(c) +
                     ", which is not a boolean (true, false, 1, 0)");
  if (*keep == (in.name == "xacro:if")) children(in, out, f);
}

// <xacro:property>: a value (lazy by default), a default, a removal, or a block
void Expander::property(const std::shared_ptr<XNode>& in, Frame& f) {
  const std::string name = str_at(required(*in, "name").value, f, *in);
  if (!is_identifier(name))
    throw XacroError("xacro:property: the name '" + name + "' is not a Python identifier");
  if (starts_with(name, "__"))
    throw XacroError("xacro:property: the name '" + name + "' starts with __ (reserved)");
  const XAttribute *value = in->attribute("value"), *def = in->attribute("default");
  const XAttribute *remove = in->attribute("remove"), *scope = in->attribute("scope");
  const XAttribute* lazy_attr = in->attribute("lazy_eval");
  const bool removing = remove && condition_value(eval_at(remove->value, f, *in)).value_or(false);
  if ((value != nullptr) + (def != nullptr) + removing > 1)
    throw XacroError("xacro:property '" + name + "': value, default and remove exclude each other");
  if (removing) {
    for (Scope* s = f.scope.get(); s; s = s->parent.get()) s->properties.erase(name);
    return;
  }
  if (def) {
    if (defined(*f.scope, name)) return;
    value = def;
  }
  // the target scope: this one, the caller's (namespaces skipped from a macro) or the top
  Scope* target = f.scope.get();
  bool lazy = !lazy_attr || condition_value(eval_at(lazy_attr->value, f, *in)).value_or(true);
  const std::string where_to = scope ? scope->value : "";
  if (where_to == "global") {
    while (target->parent) target = target->parent.get();
    lazy = false;
  } else if (where_to == "parent") {
    if (!target->parent) return;  // no parent scope at the top: xacro warns and drops it
    const bool in_macro = !target->is_namespace;
    target = target->parent.get();
    while (in_macro && target->is_namespace && target->parent) target = target->parent.get();
    lazy = false;
  }
  if (!value) {  // a block property: its content, inserted with xacro:insert_block
    target->blocks["**" + name] = Block{in, true};
    return;
  }
  Property p;
  p.file = in->file;
  p.line = value->line;
  if (lazy) {
    p.value = literal(value->value);
    p.lazy = p.value.type == Value::Type::string;
    p.text = p.value.s;
  } else {
    p.value = eval_at(value->value, f, *in, value->line);
    if (p.value.type == Value::Type::string) p.value = literal(p.value.s);
  }
  target->properties[name] = std::move(p);
}

// <xacro:macro name params>: defined in the macros in scope (a macro's are its call's own)
void Expander::macro(const std::shared_ptr<XNode>& in, Frame& f) {
  std::string name = required(*in, "name").value;
  if (starts_with(name, "xacro:")) name = name.substr(6);
  if (name == "call") throw XacroError("xacro:macro: the name 'call' is reserved");
  if (name.find('.') != std::string::npos)
    throw XacroError("xacro:macro: the name '" + name + "' has a '.' (reserved for namespaces)");
  auto m = std::make_shared<Macro>();
  m->name = name;
  m->body = in;
  if (const XAttribute* params = in->attribute("params")) m->params = parse_params(params->value);
  f.macros->macros[name] = std::move(m);
}

// a macro call: the parameters bound in a new scope below the caller's, then the body walked
void Expander::call(const XNode& in, const std::string& name, XNode& out, Frame& f) {
  const Found found = resolve(name, f);
  if (!found.macro) throw XacroError("unknown macro 'xacro:" + name + "'");
  const Deeper deeper(*this, "calls of macro '" + name + "'",
                      " (does it call itself without end?)");
  const std::shared_ptr<const Macro> m = found.macro;  // kept while the body may redefine it
  auto scope = std::make_shared<Scope>(*this, found.scope, false);
  // the call's attributes, blocks and defaults are evaluated where the macro is found: the
  // caller's scope, or for ns.m the namespace's (as xacro does)
  Frame at{found.scope, found.macros, f.macro, f.call};
  bind_parameters(*m, in, *scope, at);
  Macros local{found.macros, {}, {}};
  Frame body{scope, &local, m.get(), &in};
  children(*m->body, out, body);
}

void Expander::bind_parameters(const Macro& m, const XNode& in, Scope& scope, Frame& caller) {
  bind_attributes(m, in, scope, caller);
  bind_blocks(m, in, scope, caller);
  bind_defaults(m, in, scope, caller);
}

// the call's attributes, evaluated where the call is
void Expander::bind_attributes(const Macro& m, const XNode& in, Scope& scope, Frame& caller) {
  for (const XAttribute& a : in.attributes) {
    const bool declared = std::any_of(m.params.begin(), m.params.end(),
                                      [&](const Param& p) { return !p.block && p.name == a.name; });
    if (!declared) throw XacroError("macro '" + m.name + "' has no parameter '" + a.name + "'");
    scope.properties[a.name] = valued(eval_at(a.value, caller, in, a.line));
  }
}

// the block parameters: the call's child elements in order, walked where the call is
void Expander::bind_blocks(const Macro& m, const XNode& in, Scope& scope, Frame& caller) {
  XNode given;
  children(in, given, caller);
  auto next = given.children.begin();
  const auto skip_text = [&] {
    while (next != given.children.end() && (*next)->kind != XNode::Kind::element) ++next;
  };
  for (const Param& p : m.params) {
    if (!p.block) continue;
    skip_text();
    if (next == given.children.end())
      throw XacroError("macro '" + m.name + "': no block given for " + p.name);
    scope.blocks[p.name] = Block{*next++, p.content_only};
  }
  skip_text();
  if (next != given.children.end())
    throw XacroError("macro '" + m.name + "': unused block <" + (*next)->name + ">");
}

// the parameters not given: forwarded from the caller's scope (^), else their defaults,
// evaluated where the call is
void Expander::bind_defaults(const Macro& m, const XNode& in, Scope& scope, Frame& caller) {
  std::string missing;
  for (const Param& p : m.params) {
    if (p.block || in.attribute(p.name)) continue;
    std::optional<Value> v;
    if (p.forward) v = lookup(*caller.scope, p.name);
    if (!v && p.forward) v = builtin(p.name);
    if (!v && p.default_text) v = eval_at(*p.default_text, caller, in);
    if (!v && p.forward)
      throw XacroError("macro '" + m.name + "': parameter '" + p.name +
                       "' forwards (^) a property that is not defined");
    if (!v) {
      missing += (missing.empty() ? "" : ", ") + p.name;
      continue;
    }
    scope.properties[p.name] = valued(*v);
  }
  if (!missing.empty())
    throw XacroError("macro '" + m.name + "': parameter(s) not given: " + missing);
}

// the file at `path`, read once (a missing file is the include's error, a malformed one its own)
std::shared_ptr<XNode> Expander::document(const std::string& path) {
  if (auto it = documents_.find(path); it != documents_.end()) return it->second;
  std::string text;
  try {
    text = read_model_file(path);
  } catch (const ModelError& e) {
    throw XacroError(std::string("xacro:include: ") + e.what());
  }
  return documents_[path] = parse_xml(text, path);
}

// a file that includes itself, directly or not
void Expander::check_cycle(const std::string& path) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  for (const std::string& open : files_) {
    if (fs::weakly_canonical(open, ec) != canonical) continue;
    std::string cycle;
    for (const std::string& g : files_) cycle += fs::path(g).filename().string() + " -> ";
    throw XacroError("include cycle: " + cycle + fs::path(path).filename().string());
  }
}

// ns="n": a namespace n for the included file's properties and macros, in the frame `g`
void Expander::open_namespace(const std::string& n, Frame& f, Frame& g) {
  auto space = std::make_shared<Scope>(*this, f.scope, true);
  spaces_.push_back(space);
  Value v;
  v.type = Value::Type::space;
  v.space = space;
  f.scope->properties[n] = valued(v);
  auto macros = std::make_shared<Macros>();
  f.macros->spaces[n] = macros;
  g.scope = space;
  g.macros = macros.get();
}

// <xacro:include filename ns optional>: the file's content in place of the element
void Expander::include(const XNode& in, XNode& out, Frame& f) {
  const XAttribute& file = required(in, "filename");
  std::string name = str_at(file.value, f, in, file.line);
  // package://PKG/rest, the resource URL meshes use (example-robot-data writes its includes so):
  // $(find PKG)/rest
  if (starts_with(name, "package://")) {
    const std::string url = name.substr(10);
    const size_t slash = url.find('/');
    name = package(url.substr(0, slash)) + (slash == std::string::npos ? "" : url.substr(slash));
  }
  const std::string path = from_current_file(name);
  if (path.find_first_of("*?[") != std::string::npos)
    throw Unsupported("xacro:include of a glob pattern (" + path + ") is not supported");
  const XAttribute* optional = in.attribute("optional");
  if (optional && condition_value(eval_at(optional->value, f, in)).value_or(false) &&
      !std::filesystem::exists(path))
    return;
  check_cycle(path);
  const std::shared_ptr<XNode> root = document(path);
  Frame g = f;
  if (const XAttribute* ns = in.attribute("ns"))
    open_namespace(str_at(ns->value, f, in, ns->line), f, g);
  // the content, with `path` the file being read
  const Deeper deeper(*this, "includes");
  struct Open {
    std::vector<std::string>& files;
    ~Open() { files.pop_back(); }
  } open{files_};
  files_.push_back(path);
  children(*root, out, g);
  // the included root's namespace declarations move to the element that includes it
  for (const XAttribute& a : root->attributes)
    if (starts_with(a.name, "xmlns:") && a.name != "xmlns:xacro" && !out.attribute(a.name))
      out.set(a.name, a.value);
}

}  // namespace detail::xacro

std::string expand_xacro_string(const std::string& text, const XacroOptions& options,
                                const std::string& source) {
  return detail::xacro::Expander(options, source).run(text);
}

std::string expand_xacro(const std::string& path, const XacroOptions& options) {
  return expand_xacro_string(detail::read_model_file(path), options, path);
}

}  // namespace eldyn
