// Typed, range-checked reading of one config section, with unknown-key detection.
//
// A component reads each of its keys through a ConfigReader (giving the default, the unit,
// the allowed range and a one-line description), then calls Finish(): any key present in the
// file but never read is an error naming the key, its file and line, and the allowed keys.
// The same calls, made on an empty section with a ConfigSchema attached, produce the key
// reference in docs/configs.md, so the documentation cannot drift from the code.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/config/config_value.h"

namespace trajlab {

// A closed or open interval for numeric keys.
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;

  static NumberRange Any() { return {}; }
  static NumberRange Positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static NumberRange NonNegative() { return {0.0}; }
  static NumberRange Closed(double lo, double hi) { return {lo, hi}; }
  static NumberRange AtLeast(double lo) { return {lo}; }

  bool Contains(double v) const;
  std::string ToString() const;  // "> 0", "[0, 1]", "any"
};

// One documented key: what docs/configs.md lists.
struct ConfigKeyDoc {
  std::string section;       // "qp" ("qp[admm]" for type-specific keys)
  std::string key;           // "eps_abs"
  std::string type;          // "number", "integer", "bool", "string", "one of: a, b"
  std::string default_text;  // "1e-06"
  std::string unit;          // "m/s", "" when dimensionless
  std::string range;         // "> 0"
  std::string description;
};

class ConfigSchema {
 public:
  void Add(ConfigKeyDoc doc);
  const std::vector<ConfigKeyDoc>& keys() const { return keys_; }
  std::string ToMarkdown() const;  // one table per section

 private:
  std::vector<ConfigKeyDoc> keys_;
};

class ConfigReader {
 public:
  // `section` may be nullptr (the section is absent: every key takes its default).
  // `path` is the section's dotted name used in messages ("qp", "robot").
  ConfigReader(const ConfigValue* section, std::string path, ConfigSchema* schema = nullptr);

  double Number(const std::string& key, double default_value, NumberRange range,
                const std::string& unit, const std::string& description);
  int Integer(const std::string& key, int default_value, int min, int max,
              const std::string& description);
  bool Bool(const std::string& key, bool default_value, const std::string& description);
  std::string String(const std::string& key, const std::string& default_value,
                     const std::string& description);
  // A string restricted to `allowed`; an unknown value lists them.
  std::string Choice(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& allowed, const std::string& description);
  // A required choice (no default): the `type` of a stage. An absent key is an error.
  std::string RequiredChoice(const std::string& key, const std::vector<std::string>& allowed,
                             const std::string& description);

  bool Has(const std::string& key) const;
  // Reader of a nested map (absent -> defaults); the key counts as read.
  ConfigReader Section(const std::string& key, const std::string& description);
  // Changes the section label used for schema rows (e.g. "qp[admm]" for type-specific keys).
  void SetSchemaSection(const std::string& label) { schema_section_ = label; }
  const std::string& schema_section() const { return schema_section_; }

  // A map of free-form scalar options passed through to a third-party library (Ipopt's or
  // NLopt's own option names, which trajlab does not know): key -> (text, location). The key
  // counts as read; its entries are for the caller to validate (absent -> empty).
  struct ScalarEntry {
    std::string key;
    std::string text;
    ConfigLocation location;
  };
  std::vector<ScalarEntry> ScalarMap(const std::string& key, const std::string& description);

  // Throws ConfigError for the first key that was never read.
  void Finish() const;

  // A failure of options read from this section that the per-key ranges cannot express
  // (cross-key rules such as degree >= 2k - 1): ConfigError "file:line: path: why".
  [[noreturn]] void Invalid(const std::string& why) const;
  // Invalid(why) when `options.IsValid(&why)` is false (every Options struct has IsValid).
  template <typename Options>
  void RequireValid(const Options& options) const {
    std::string why;
    if (!options.IsValid(&why)) Invalid(why);
  }

  const std::string& path() const { return path_; }
  ConfigLocation location() const;

 private:
  const ConfigValue* Lookup(const std::string& key);
  [[noreturn]] void Fail(const ConfigValue& value, const std::string& key,
                         const std::string& what) const;
  void Document(const std::string& key, const std::string& type, const std::string& default_text,
                const std::string& unit, const std::string& range,
                const std::string& description);

  const ConfigValue* section_;
  std::string path_;
  std::string schema_section_;
  ConfigSchema* schema_;
  std::vector<std::string> read_keys_;
};

}  // namespace trajlab
