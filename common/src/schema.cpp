// Schema: typed case keys bound to fields, read from the command line (CLI11), a stage case file and the
// whole-run case (toml++), written back as TOML, as a stage command and as a Markdown reference.
#include "roadvib/common/schema.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <toml++/toml.h>

#include "roadvib/common/error.hpp"

namespace roadvib {

std::string flag_of(const std::string& key) {
  std::string f = "--" + key;
  for (auto& c : f)
    if (c == '_') c = '-';
  return f;
}

std::string exact(double v) { return fmt::format("{}", v); }

std::string value_text(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) return std::isinf(*d) ? (*d > 0 ? "inf" : "-inf") : exact(*d);
  if (auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  return std::get<bool>(v) ? "true" : "false";
}

std::string toml_value(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) {
    if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
    std::string t = exact(*d);
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
    return t;
  }
  if (auto* s = std::get_if<std::string>(&v)) {
    std::string o = "\"";
    for (char c : *s) {
      if (c == '"' || c == '\\') o += '\\';
      o += c;
    }
    return o + "\"";
  }
  return value_text(v);
}

double parse_number(const std::string& text, const std::string& item, bool allow_inf) {
  std::string t = text;
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.pop_back();
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.erase(0, 1);
  if (allow_inf && t == "inf") return INFINITY;
  double v = 0;
  const char* b = t.data();
  auto [p, ec] = std::from_chars(b, b + t.size(), v);
  if (t.empty() || ec != std::errc() || p != b + t.size()) throw InputError(item, "expected a number, got '" + text + "'");
  if (!std::isfinite(v)) throw InputError(item, "expected a finite number, got '" + text + "'");
  return v;
}

namespace {

int node_line(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

/// A path read from the case file `case_file`: a relative one is taken from the case file's folder.
std::string relative_to_case(const std::string& p, const std::string& case_file) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(case_file).parent_path() / p).lexically_normal().string();
}

/// A path as the resolved case writes it: absolute, so that the case runs the same from any folder.
std::string absolute_path(const std::string& p) {
  if (p.empty()) return p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

const char* type_word(KeyType t) {
  switch (t) {
    case KeyType::number: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::text: return "a string";
    case KeyType::boolean: return "true or false";
  }
  return "?";
}

}  // namespace

/// One bound key: conversions between its field and the value, text and TOML forms.
struct Schema::Entry {
  std::function<void(const Value&, const std::string& item)> set;
  std::function<std::optional<Value>()> get;
  std::function<void(const std::string&, const std::string& item)> set_text;
  // Custom TOML forms (lists, arrays of tables): read from the node, written as TOML text.
  std::function<void(const toml::node&, const std::string& item, const std::string& file)> read_node;
  std::function<std::string()> toml_text;
  std::function<std::string(const std::string& prefix)> toml_lines;  // add_toml: whole lines
  std::string raw;           // command-line text
  bool flag = false, raw_flag = false, no_cli = false;
  CLI::Option* opt = nullptr;
  std::string origin;
};

Schema::Schema(std::string stage, std::string section) : stage_(std::move(stage)), section_(std::move(section)) {}
Schema::~Schema() = default;

void Schema::push(KeyInfo info, std::unique_ptr<Entry> e) {
  if (info.case_id.empty()) info.case_id = section_.empty() ? info.key : section_ + "." + info.key;
  if (info.case_id == "-") info.case_id.clear();
  if (auto v = e->get()) info.default_text = value_text(*v);
  info_.push_back(std::move(info));
  entries_.push_back(std::move(e));
}

namespace {

// Conversions of a Value into each field type (the whole-run reader has checked the TOML type).
void assign(double& f, const Value& v, const std::string& item) {
  if (auto* d = std::get_if<double>(&v)) f = *d;
  else if (auto* i = std::get_if<std::int64_t>(&v)) f = double(*i);
  else throw InputError(item, "expected a number");
}
void assign(int& f, const Value& v, const std::string& item) {
  if (auto* i = std::get_if<std::int64_t>(&v)) f = int(*i);
  else throw InputError(item, "expected an integer");
}
void assign(std::string& f, const Value& v, const std::string& item) {
  if (auto* s = std::get_if<std::string>(&v)) f = *s;
  else throw InputError(item, "expected a string");
}
void assign(bool& f, const Value& v, const std::string& item) {
  if (auto* b = std::get_if<bool>(&v)) f = *b;
  else throw InputError(item, "expected true or false");
}
void assign(std::optional<double>& f, const Value& v, const std::string& item) {
  double d = 0;
  assign(d, v, item);
  f = d;
}

Value from_text(KeyType t, const std::string& text, const std::string& item) {
  switch (t) {
    case KeyType::number: return parse_number(text, item);
    case KeyType::integer: {
      std::int64_t v = 0;
      auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || ec != std::errc() || p != text.data() + text.size())
        throw InputError(item, "expected an integer, got '" + text + "'");
      return v;
    }
    case KeyType::boolean:
      if (text == "true" || text == "1") return true;
      if (text == "false" || text == "0") return false;
      throw InputError(item, "expected true or false, got '" + text + "'");
    case KeyType::text: break;
  }
  return text;
}

template <class T>
std::optional<Value> current(const T& f) {
  if constexpr (std::is_same_v<T, std::optional<double>>) {
    return f ? std::optional<Value>(*f) : std::nullopt;
  } else if constexpr (std::is_same_v<T, int>) {
    return Value(std::int64_t(f));
  } else {
    return Value(f);
  }
}

template <class T>
KeyType type_of() {
  if constexpr (std::is_same_v<T, int>) return KeyType::integer;
  else if constexpr (std::is_same_v<T, std::string>) return KeyType::text;
  else if constexpr (std::is_same_v<T, bool>) return KeyType::boolean;
  else return KeyType::number;
}

}  // namespace

#define ROADVIB_SCHEMA_ADD(T)                                                                                    \
  void Schema::add(const std::string& key, T& value, const std::string& help, const std::string& case_id) {     \
    auto e = std::make_unique<Entry>();                                                                          \
    const KeyType kt = type_of<T>();                                                                             \
    e->set = [&value](const Value& v, const std::string& item) { assign(value, v, item); };                     \
    e->get = [&value] { return current(value); };                                                               \
    e->set_text = [&value, kt](const std::string& t, const std::string& item) {                                 \
      assign(value, from_text(kt, t, item), item);                                                               \
    };                                                                                                           \
    e->flag = kt == KeyType::boolean;                                                                            \
    push({key, case_id, kt, help, {}, false}, std::move(e));                                                     \
  }
ROADVIB_SCHEMA_ADD(double)
ROADVIB_SCHEMA_ADD(int)
ROADVIB_SCHEMA_ADD(std::string)
ROADVIB_SCHEMA_ADD(bool)
ROADVIB_SCHEMA_ADD(std::optional<double>)
#undef ROADVIB_SCHEMA_ADD

void Schema::add_path(const std::string& key, std::string& value, const std::string& help, const std::string& case_id) {
  add(key, value, help, case_id);
  info_.back().path = true;
}

void Schema::add_text(const std::string& key, const std::string& help,
                      std::function<void(const std::string&, const std::string&)> parse, std::function<std::string()> format,
                      const std::string& case_id) {
  auto e = std::make_unique<Entry>();
  e->set = [parse](const Value& v, const std::string& item) {
    if (auto* s = std::get_if<std::string>(&v)) return parse(*s, item);
    throw InputError(item, "expected a string");
  };
  e->get = [format] { return std::optional<Value>(format()); };
  e->set_text = parse;
  push({key, case_id, KeyType::text, help, {}, true}, std::move(e));
}

void Schema::add(const std::string& key, unsigned& value, const std::string& help, const std::string& case_id) {
  auto e = std::make_unique<Entry>();
  auto put = [&value](std::int64_t v, const std::string& item) {
    if (v < 0 || v > std::int64_t(0xffffffffu)) throw InputError(item, "expected an integer >= 0");
    value = unsigned(v);
  };
  e->set = [put](const Value& v, const std::string& item) {
    if (auto* i = std::get_if<std::int64_t>(&v)) return put(*i, item);
    throw InputError(item, "expected an integer");
  };
  e->get = [&value] { return std::optional<Value>(std::int64_t(value)); };
  e->set_text = [put](const std::string& t, const std::string& item) {
    put(std::get<std::int64_t>(from_text(KeyType::integer, t, item)), item);
  };
  push({key, case_id, KeyType::integer, help, {}, false}, std::move(e));
}

namespace {

std::vector<std::string> split_list(const std::string& t) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : t + ",")
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  return out;
}

}  // namespace

namespace {

// The element conversions of the list keys: text element -> T (command line), TOML element -> T.
double list_item(const std::string& t, const std::string& item, double*) { return parse_number(t, item); }
std::string list_item(const std::string& t, const std::string&, std::string*) { return t; }
std::optional<double> toml_item(const toml::node& n, double*) {
  auto x = n.value<double>();
  return x && std::isfinite(*x) ? x : std::nullopt;
}
std::optional<std::string> toml_item(const toml::node& n, std::string*) { return n.value_exact<std::string>(); }
std::string text_item(double v) { return exact(v); }
std::string text_item(const std::string& v) { return v; }

}  // namespace

template <class T>
void Schema::add_list(const std::string& key, std::vector<T>& value, const std::string& help, const std::string& case_id,
                      const std::string& what) {
  auto e = std::make_unique<Entry>();
  e->set_text = [&value](const std::string& t, const std::string& item) {
    std::vector<T> v;
    const auto parts = split_list(t);
    for (std::size_t i = 0; i < parts.size(); ++i)
      v.push_back(list_item(parts[i], fmt::format("{}[{}]", item, i), static_cast<T*>(nullptr)));
    value = v;
  };
  e->set = [setter = e->set_text, what](const Value& v, const std::string& item) {
    if (auto* s = std::get_if<std::string>(&v)) return setter(*s, item);
    throw InputError(item, "expected " + what);
  };
  e->get = [&value] {
    std::string t;
    for (std::size_t i = 0; i < value.size(); ++i) t += (i ? "," : "") + text_item(value[i]);
    return std::optional<Value>(t);
  };
  e->read_node = [&value, what](const toml::node& n, const std::string& item, const std::string& file) {
    const auto* a = n.as_array();
    if (!a) throw InputError(item, "expected " + what, file, node_line(n));
    std::vector<T> v;
    for (std::size_t i = 0; i < a->size(); ++i) {
      auto x = toml_item((*a)[i], static_cast<T*>(nullptr));
      if (!x) throw InputError(fmt::format("{}[{}]", item, i), "expected " + what, file, node_line((*a)[i]));
      v.push_back(*x);
    }
    value = v;
  };
  e->toml_text = [&value] {
    std::string t = "[";
    for (std::size_t i = 0; i < value.size(); ++i) t += (i ? ", " : "") + toml_value(value[i]);
    return t + "]";
  };
  push({key, case_id, KeyType::text, help, {}, true}, std::move(e));
}

void Schema::add(const std::string& key, std::vector<double>& value, const std::string& help, const std::string& case_id) {
  add_list(key, value, help, case_id, "an array of finite numbers");
}

void Schema::add(const std::string& key, std::vector<std::string>& value, const std::string& help,
                 const std::string& case_id) {
  add_list(key, value, help, case_id, "an array of strings");
}

void Schema::add_toml(const std::string& key, const std::string& help,
                      std::function<void(const void*, const std::string&, const std::string&)> read,
                      std::function<std::string(const std::string&)> write) {
  auto e = std::make_unique<Entry>();
  e->set = [key](const Value&, const std::string& item) { throw InputError(item, key + " is set in a case file only"); };
  e->get = [] { return std::optional<Value>(); };
  e->set_text = [key](const std::string&, const std::string& item) {
    throw InputError(item, key + " is set in a case file only");
  };
  e->read_node = [read](const toml::node& n, const std::string& item, const std::string& file) { read(&n, item, file); };
  e->toml_lines = write;
  e->no_cli = true;
  push({key, "", KeyType::text, help, {}, true}, std::move(e));
}

void Schema::add_table(const std::string& key, const std::string& flag, std::map<std::string, double>& values,
                       const std::string& help) {
  table_ = std::make_unique<Table>(Table{key, flag, help, &values, {}, nullptr});
}

std::string Schema::table_key() const { return table_ ? table_->key : std::string(); }

Schema::Entry& Schema::entry(const std::string& key) {
  for (std::size_t i = 0; i < info_.size(); ++i)
    if (info_[i].key == key) return *entries_[i];
  throw std::logic_error(stage_ + ": no key '" + key + "' in the schema");
}
const Schema::Entry& Schema::entry(const std::string& key) const { return const_cast<Schema*>(this)->entry(key); }

const KeyInfo* Schema::find(const std::string& key) const {
  for (const auto& k : info_)
    if (k.key == key) return &k;
  return nullptr;
}

const KeyInfo* Schema::find_case_id(const std::string& id) const {
  for (const auto& k : info_)
    if (!k.case_id.empty() && k.case_id == id) return &k;
  return nullptr;
}

void Schema::add_to(CLI::App& app) {
  for (std::size_t i = 0; i < info_.size(); ++i) {
    auto& e = *entries_[i];
    const auto& k = info_[i];
    const std::string help = k.help + (k.case_id.empty() || k.case_id == k.key ? "" : " [case: " + k.case_id + "]");
    if (e.no_cli) continue;
    if (e.flag)
      e.opt = app.add_flag(flag_of(k.key), e.raw_flag, help);
    else
      e.opt = app.add_option(flag_of(k.key), e.raw, help)
                  ->default_str(k.default_text)
                  ->type_name(k.structured           ? "LIST"
                              : k.type == KeyType::number  ? "FLOAT"
                              : k.type == KeyType::integer ? "INT"
                                                           : "TEXT");
  }
  if (table_) table_->opt = app.add_option(table_->flag, table_->raw, table_->help + " (NAME=VALUE, repeatable)");
}

void Schema::apply_command_line() {
  for (std::size_t i = 0; i < info_.size(); ++i) {
    auto& e = *entries_[i];
    if (!e.opt || e.opt->count() == 0) continue;
    const std::string item = flag_of(info_[i].key);
    if (e.flag)
      e.set(Value(e.raw_flag), item);
    else
      e.set_text(e.raw, item);
    e.origin = item;
  }
  if (table_)
    for (const auto& s : table_->raw) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throw InputError(table_->flag, "expected NAME=VALUE, got '" + s + "'");
      const std::string name = s.substr(0, eq);
      (*table_->values)[name] = parse_number(s.substr(eq + 1), table_->flag + " " + name);
    }
}

void Schema::apply_toml(const std::string& path, const std::string& table) {
  case_file_ = path, case_table_ = table;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("--case", "is a directory, expected a TOML case file", path);
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError("case file", std::string(e.description()), path, static_cast<int>(e.source().begin.line));
  }
  const toml::table* tp = &root;
  if (!table.empty()) {
    // A case of this stage holds its table only: another key or table is a mistake, not left to others.
    for (auto&& [k, node] : root)
      if (k.str() != table)
        throw InputError(std::string(k.str()), "unknown " + std::string(node.is_table() ? "table" : "key") + " of " + stage_ +
                                                   "'s case (it reads [" + table + "] only)",
                         path, static_cast<int>(k.source().begin.line));
    const toml::node* n = root.get(table);
    if (!n) return;
    tp = n->as_table();
    if (!tp) throw InputError(table, "expected a table [" + table + "]", path, node_line(*n));
  }
  const std::string prefix = table.empty() ? "" : table + ".";
  for (auto&& [k, node] : *tp) {
    const std::string key(k.str());
    const std::string item = prefix + key;
    const int line = table.empty() ? node_line(node) : static_cast<int>(k.source().begin.line);
    if (table_ && key == table_->key) {
      auto* sub = node.as_table();
      if (!sub) throw InputError(key, "expected a table [" + key + "]", path, line);
      for (auto&& [nk, nv] : *sub) {
        const std::string name(nk.str());
        auto v = nv.value<double>();
        if (!v || !std::isfinite(*v)) throw InputError(key + "." + name, "expected a finite number", path, node_line(nv));
        bool on_cli = false;
        for (const auto& s : table_->raw) on_cli = on_cli || s.rfind(name + "=", 0) == 0;
        if (!on_cli) (*table_->values)[name] = *v;
        lines_[key + "." + name] = node_line(nv);
      }
      continue;
    }
    const KeyInfo* info = find(key);
    if (!info) throw InputError(item, "unknown key of " + stage_ + " (see " + stage_ + " --help)", path, line);
    auto& e = entry(key);
    if (e.opt && e.opt->count() > 0) continue;  // the command line wins
    if (e.read_node) {
      e.read_node(node, item, path);
      e.origin = fmt::format("{}:{}", path, line);
      continue;
    }
    Value v = read_toml_value(&node, info->type, item, path);
    if (info->path) v = relative_to_case(std::get<std::string>(v), path);
    try {
      e.set(v, item);
    } catch (const InputError& err) {
      throw InputError(item, err.what(), path, node_line(node));
    }
    e.origin = fmt::format("{}:{}", path, line);
  }
}

Value read_toml_value(const void* node, KeyType t, const std::string& item, const std::string& file) {
  const auto& n = *static_cast<const toml::node*>(node);
  std::optional<Value> v;
  switch (t) {
    case KeyType::number:
      if (n.is_number()) v = *n.value<double>();
      break;
    case KeyType::integer:
      if (auto x = n.as_integer()) v = std::int64_t(x->get());
      break;
    case KeyType::text:
      if (auto x = n.value_exact<std::string>()) v = *x;
      break;
    case KeyType::boolean:
      if (auto x = n.value_exact<bool>()) v = *x;
      break;
  }
  if (!v) throw InputError(item, std::string("expected ") + type_word(t), file, node_line(n));
  if (auto* d = std::get_if<double>(&*v); d && !std::isfinite(*d))
    throw InputError(item, "expected a finite number", file, node_line(n));
  return *v;
}

void Schema::set(const std::string& key, const Value& v, const std::string& origin) {
  auto& e = entry(key);
  e.set(v, origin.empty() ? key : origin);
  e.origin = origin;
}

void Schema::set_text(const std::string& key, const std::string& text, const std::string& origin) {
  auto& e = entry(key);
  e.set_text(text, origin.empty() ? flag_of(key) : origin);
  e.origin = origin;
}

std::optional<Value> Schema::value(const std::string& key) const { return entry(key).get(); }

std::string Schema::text(const std::string& key) const {
  const auto v = entry(key).get();
  return v ? value_text(*v) : std::string();
}

std::string Schema::origin(const std::string& key) const { return entry(key).origin; }

int Schema::line_of(const std::string& table, const std::string& name) const {
  auto it = lines_.find(table + "." + name);
  return it == lines_.end() ? 0 : it->second;
}

std::string Schema::to_toml(const std::string& table) const {
  std::ostringstream s;
  if (!table.empty()) s << "[" << table << "]\n";
  for (std::size_t i = 0; i < info_.size(); ++i) {
    const auto& e = *entries_[i];
    if (e.toml_lines) continue;
    if (e.toml_text)
      s << info_[i].key << " = " << e.toml_text() << "\n";
    else if (auto v = e.get())
      s << info_[i].key << " = "
        << toml_value(info_[i].path ? Value(absolute_path(std::get<std::string>(*v))) : *v) << "\n";
  }
  for (const auto& e : entries_)
    if (e->toml_lines) s << e->toml_lines(table.empty() ? "" : table + ".");
  if (table_) {
    s << "\n[" << table_->key << "]\n";
    for (const auto& [n, v] : *table_->values) s << n << " = " << toml_value(v) << "\n";
  }
  return s.str();
}

std::vector<std::string> Schema::command_line() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < info_.size(); ++i) {
    const auto v = entries_[i]->get();
    if (!v || value_text(*v).empty()) continue;
    out.push_back(flag_of(info_[i].key) + "=" + value_text(*v));
  }
  if (table_)
    for (const auto& [n, v] : *table_->values) out.insert(out.end(), {table_->flag, n + "=" + exact(v)});
  return out;
}

std::string message_of(const InputError& e) {
  std::string prefix;
  if (!e.file().empty()) prefix = e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : std::string()) + ": ";
  prefix += e.item() + ": ";
  const std::string w = e.what();
  return w.rfind(prefix, 0) == 0 ? w.substr(prefix.size()) : w;
}

bool split_origin(const std::string& origin, std::string& file, int& line) {
  const auto colon = origin.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= origin.size() ||
      origin.find_first_not_of("0123456789", colon + 1) != std::string::npos || origin.rfind("--", 0) == 0)
    return false;
  file = origin.substr(0, colon);
  line = std::atoi(origin.c_str() + colon + 1);
  return true;
}

InputError Schema::located(const InputError& e, bool whole_run) const {
  if (!e.file().empty()) return e;
  const std::string& item = e.item();
  for (std::size_t i = 0; i < info_.size(); ++i) {
    const auto& k = info_[i];
    const std::string flag = flag_of(k.key);
    if (item != flag && item.rfind(flag + " ", 0) != 0) continue;
    const std::string rest = item.substr(flag.size());  // " layer 2", or nothing
    const std::string& origin = entries_[i]->origin;
    const std::string name = whole_run && !k.case_id.empty() ? k.case_id
                             : case_table_.empty()            ? k.key
                                                              : case_table_ + "." + k.key;
    std::string file;
    int line = 0;
    if (split_origin(origin, file, line)) return InputError(name + rest, message_of(e), file, line);
    if (origin.rfind("-", 0) == 0) return InputError(origin + rest, message_of(e));  // another option set it
    if (whole_run && !k.case_id.empty()) return InputError(k.case_id + rest, message_of(e));
    return e;
  }
  return e;
}

std::string Schema::reference_markdown() const {
  std::ostringstream s;
  s << "| key (stage case, `" << stage_ << " --KEY`) | whole-run case | type | default | meaning |\n|---|---|---|---|---|\n";
  auto cell = [](std::string t) {
    for (std::size_t at = 0; (at = t.find('|', at)) != std::string::npos; at += 2) t.replace(at, 1, "\\|");
    return t;
  };
  for (const auto& k : info_)
    s << "| `" << k.key << "` | " << (k.case_id.empty() ? "-" : "`" + k.case_id + "`") << " | "
      << (k.structured ? "text (structured)" : k.path ? "a path" : type_word(k.type)) << " | "
      << (k.default_text.empty() ? "-" : "`" + cell(k.default_text) + "`") << " | " << cell(k.help) << " |\n";
  if (table_) s << "| `[" << table_->key << "]` | - | table of numbers | - | " << cell(table_->help) << " |\n";
  return s.str();
}

}  // namespace roadvib
