// One schema per stage: every key of a stage's typed case with its type, unit (in the key's name), default
// and help, bound to the case's fields. The same schema serves the stage's command line (--kebab-case flags,
// CLI11), the stage's own TOML case file (flat keys, toml++), the whole-run case file (each key at its place
// `section.key`, read by the pipeline) and the generated case-file reference. Errors name the file and line
// or the option as the user wrote it; the command line wins over a case file.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "roadvib/common/error.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace roadvib {

/// A scalar value of a case key.
using Value = std::variant<double, std::int64_t, std::string, bool>;
enum class KeyType { number, integer, text, boolean };

/// What a schema says of one key.
struct KeyInfo {
  std::string key;      // the stage's key, snake_case with its SI unit ("fmax_hz")
  std::string case_id;  // its place in the whole-run case ("ground.fmax_hz"); empty: not in the whole-run case
  KeyType type = KeyType::text;
  std::string help, default_text;  // default_text: the value at registration ("" for an unset optional)
  bool structured = false;         // a text form of a structured value (layers, lists): TOML arrays in the whole run
  bool path = false;               // a file or folder: relative in a case file means relative to that file's folder
};

class Schema {
 public:
  /// `stage`: the program's name (in messages); `section`: the whole-run section of its keys by default.
  Schema(std::string stage, std::string section);
  ~Schema();
  Schema(const Schema&) = delete;
  Schema& operator=(const Schema&) = delete;

  /// Registers a key bound to `value` (its current content is the default). `case_id`: the key's place in
  /// the whole-run case; empty: "SECTION.KEY"; "-": not in the whole-run case (paths the pipeline supplies).
  void add(const std::string& key, double& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, int& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, std::string& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, bool& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, std::optional<double>& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, unsigned& value, const std::string& help, const std::string& case_id = {});
  /// A file or folder path. A relative path in a case file is relative to the case file's folder (on the
  /// command line, to the working directory); the resolved case (to_toml) writes it absolute.
  void add_path(const std::string& key, std::string& value, const std::string& help, const std::string& case_id = {});
  /// Lists: TOML arrays; "a,b,c" on the command line.
  void add(const std::string& key, std::vector<double>& value, const std::string& help, const std::string& case_id = {});
  void add(const std::string& key, std::vector<std::string>& value, const std::string& help,
           const std::string& case_id = {});
  /// A key read from its TOML node by `read(node, item, file)` (node: a const toml::node*; an array of tables,
  /// for instance) and written back as TOML text by `write()` (whole lines, after the scalar keys); it has no
  /// command-line form.
  void add_toml(const std::string& key, const std::string& help,
                std::function<void(const void* node, const std::string& item, const std::string& file)> read,
                std::function<std::string(const std::string& prefix)> write);
  /// A key that reads and writes as text (command line, stage TOML) and is bound to any typed value by
  /// `parse(text, item)` (throws InputError naming `item`) and `format()`.
  void add_text(const std::string& key, const std::string& help,
                std::function<void(const std::string& text, const std::string& item)> parse,
                std::function<std::string()> format, const std::string& case_id = {});
  /// A table of named numbers (model parameters): a TOML table [KEY], and `--FLAG NAME=VALUE` (repeatable).
  void add_table(const std::string& key, const std::string& flag, std::map<std::string, double>& values,
                 const std::string& help);

  /// Command-line flags for every key (call before app.parse); apply_command_line() after it.
  void add_to(CLI::App& app);
  void apply_command_line();
  /// Reads a stage case file (flat keys; unknown keys and wrong types are InputErrors with file:line).
  /// Keys given on the command line keep their command-line value. With `table`, the keys are those of
  /// the file's [table] (named "table.key" in errors) and the file's other tables are left to other readers.
  void apply_toml(const std::string& path, const std::string& table = {});

  /// Sets a key from a typed value or from its command-line text; `origin` ("FILE:LINE" or the option)
  /// names it in later errors.
  void set(const std::string& key, const Value& v, const std::string& origin);
  void set_text(const std::string& key, const std::string& text, const std::string& origin);
  /// The typed value (nullopt for an unset optional).
  std::optional<Value> value(const std::string& key) const;
  /// The value as text in its command-line form ("" for an unset optional).
  std::string text(const std::string& key) const;
  /// Where the key was set ("" for a default).
  std::string origin(const std::string& key) const;
  int line_of(const std::string& table, const std::string& name) const;
  const std::string& case_file() const { return case_file_; }

  const std::string& stage() const { return stage_; }
  const std::vector<KeyInfo>& keys() const { return info_; }
  const KeyInfo* find(const std::string& key) const;
  const KeyInfo* find_case_id(const std::string& case_id) const;
  /// The table key's name ("parameters"), or "" if the schema has none.
  std::string table_key() const;

  /// The resolved case as the stage's TOML (every key, defaults filled in), under [table] if given.
  std::string to_toml(const std::string& table = {}) const;
  /// `--flag=value` for every key with a value (the equivalent stage command, defaults included).
  std::vector<std::string> command_line() const;
  /// A Markdown table of the keys (key, whole-run place, type, default, help).
  std::string reference_markdown() const;

  /// `e` (thrown by the stage's checks, naming an option: "--fmax-hz", "--soil layer 2") named as the user
  /// gave the key: set in a case file, "FILE:LINE: KEY: ..." (the stage key, or with `whole_run` the key's
  /// whole-run place "ground.fmax_hz"); set by another option, that option; left at its default, the option
  /// (the whole-run place with `whole_run`). Other errors are returned unchanged.
  InputError located(const InputError& e, bool whole_run = false) const;

 private:
  struct Entry;
  void push(KeyInfo info, std::unique_ptr<Entry> e);
  template <class T>
  void add_list(const std::string& key, std::vector<T>& value, const std::string& help, const std::string& case_id,
                const std::string& what);
  Entry& entry(const std::string& key);
  const Entry& entry(const std::string& key) const;
  std::string stage_, section_, case_file_, case_table_;
  std::vector<KeyInfo> info_;
  std::vector<std::unique_ptr<Entry>> entries_;
  struct Table {
    std::string key, flag, help;
    std::map<std::string, double>* values;
    std::vector<std::string> raw;
    CLI::Option* opt = nullptr;
  };
  std::unique_ptr<Table> table_;
  std::map<std::string, int> lines_;
};

/// "speed_kmh" -> "--speed-kmh".
std::string flag_of(const std::string& key);
/// Shortest text that reads back to the same double.
std::string exact(double v);
/// A value in TOML syntax (strings quoted, doubles with a decimal point, inf as inf).
std::string toml_value(const Value& v);
/// A value in command-line form.
std::string value_text(const Value& v);
/// A scalar TOML node (a const toml::node*) as a value of type `t`: InputError(item, ..., file, line) for a
/// wrong type or a non-finite number.
Value read_toml_value(const void* node, KeyType t, const std::string& item, const std::string& file);

/// The case of `bind`'s stage as its resolved TOML (every key, defaults filled in), from a copy of `c`.
template <class Case>
std::string resolved_case_toml(const std::string& stage, const std::string& section, void (*bind)(Schema&, Case&),
                               Case c) {
  Schema s(stage, section);
  bind(s, c);
  return s.to_toml();
}

/// Parses a finite number (or, with allow_inf, "inf"); throws InputError(item, ...) otherwise.
double parse_number(const std::string& text, const std::string& item, bool allow_inf = false);

/// What an InputError says after its "FILE:LINE: ITEM: " prefix.
std::string message_of(const InputError& e);
/// "FILE:LINE" split into the file and the line; false for anything else (an option, a name).
bool split_origin(const std::string& origin, std::string& file, int& line);

}  // namespace roadvib
