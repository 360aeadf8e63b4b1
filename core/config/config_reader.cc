#include "core/config/config_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace trajlab {
namespace {

std::string FormatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  const std::string lower = [&] {
    std::string s = text;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  }();
  if (lower == ".inf" || lower == "+.inf" || lower == "inf") {
    *value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (lower == "-.inf" || lower == "-inf") {
    *value = -std::numeric_limits<double>::infinity();
    return true;
  }
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && errno != ERANGE && !std::isnan(*value);
}

}  // namespace

bool NumberRange::Contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = min_exclusive ? v > min : v >= min;
  const bool below = max_exclusive ? v < max : v <= max;
  return above && below;
}

std::string NumberRange::ToString() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (!has_min && !has_max) return "any";
  if (has_min && !has_max) return (min_exclusive ? "> " : ">= ") + FormatNumber(min);
  if (!has_min) return (max_exclusive ? "< " : "<= ") + FormatNumber(max);
  return std::string(min_exclusive ? "(" : "[") + FormatNumber(min) + ", " + FormatNumber(max) +
         (max_exclusive ? ")" : "]");
}

void ConfigSchema::Add(ConfigKeyDoc doc) {
  for (const ConfigKeyDoc& existing : keys_) {
    if (existing.section == doc.section && existing.key == doc.key) return;
  }
  keys_.push_back(std::move(doc));
}

std::string ConfigSchema::ToMarkdown() const {
  std::ostringstream os;
  std::string current;
  for (const ConfigKeyDoc& k : keys_) {
    if (k.section != current) {
      current = k.section;
      os << "\n### `" << current << "`\n\n"
         << "| key | type | default | unit | allowed | meaning |\n"
         << "| --- | --- | --- | --- | --- | --- |\n";
    }
    os << "| `" << k.key << "` | " << k.type << " | " << (k.default_text.empty() ? "—" : "`" + k.default_text + "`")
       << " | " << (k.unit.empty() ? "—" : k.unit) << " | " << (k.range.empty() ? "—" : k.range)
       << " | " << k.description << " |\n";
  }
  return os.str();
}

ConfigReader::ConfigReader(const ConfigValue* section, std::string path, ConfigSchema* schema)
    : section_(section), path_(std::move(path)), schema_section_(path_), schema_(schema) {
  if (section_ != nullptr && !section_->is_map() && !section_->is_null()) {
    throw ConfigError(section_->location().ToString() + ": '" + path_ +
                      "' must be a map of keys, got '" + section_->ToFlowText() + "'");
  }
}

ConfigLocation ConfigReader::location() const {
  return section_ ? section_->location() : ConfigLocation{};
}

const ConfigValue* ConfigReader::Lookup(const std::string& key) {
  read_keys_.push_back(key);
  const ConfigValue* value = section_ ? section_->Find(key) : nullptr;
  return value && !value->is_null() ? value : nullptr;
}

void ConfigReader::Fail(const ConfigValue& value, const std::string& key,
                        const std::string& what) const {
  throw ConfigError(value.location().ToString() + ": " + path_ + "." + key + ": " + what);
}

void ConfigReader::Document(const std::string& key, const std::string& type,
                            const std::string& default_text, const std::string& unit,
                            const std::string& range, const std::string& description) {
  if (schema_) schema_->Add({schema_section_, key, type, default_text, unit, range, description});
}

double ConfigReader::Number(const std::string& key, double default_value, NumberRange range,
                            const std::string& unit, const std::string& description) {
  Document(key, "number", FormatNumber(default_value), unit, range.ToString(), description);
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return default_value;
  double parsed = 0.0;
  if (value->kind() != ConfigValue::Kind::kScalar || !ParseDouble(value->scalar(), &parsed)) {
    Fail(*value, key, "expected a number, got '" + value->ToFlowText() + "'");
  }
  if (!range.Contains(parsed)) {
    Fail(*value, key, FormatNumber(parsed) + " is out of range (allowed: " + range.ToString() + ")");
  }
  return parsed;
}

int ConfigReader::Integer(const std::string& key, int default_value, int min, int max,
                          const std::string& description) {
  const std::string range = NumberRange::Closed(min, max).ToString();
  Document(key, "integer", std::to_string(default_value), "", range, description);
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return default_value;
  double parsed = 0.0;
  if (value->kind() != ConfigValue::Kind::kScalar || !ParseDouble(value->scalar(), &parsed) ||
      parsed != std::floor(parsed)) {
    Fail(*value, key, "expected an integer, got '" + value->ToFlowText() + "'");
  }
  if (parsed < min || parsed > max) {
    Fail(*value, key, value->scalar() + " is out of range (allowed: " + range + ")");
  }
  return static_cast<int>(parsed);
}

bool ConfigReader::Bool(const std::string& key, bool default_value,
                        const std::string& description) {
  Document(key, "bool", default_value ? "true" : "false", "", "true, false", description);
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return default_value;
  if (value->kind() == ConfigValue::Kind::kScalar) {
    const std::string& s = value->scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  Fail(*value, key, "expected true or false, got '" + value->ToFlowText() + "'");
}

std::string ConfigReader::String(const std::string& key, const std::string& default_value,
                                 const std::string& description) {
  Document(key, "string", default_value, "", "", description);
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return default_value;
  if (value->kind() != ConfigValue::Kind::kScalar) {
    Fail(*value, key, "expected a string, got '" + value->ToFlowText() + "'");
  }
  return value->scalar();
}

std::string ConfigReader::Choice(const std::string& key, const std::string& default_value,
                                 const std::vector<std::string>& allowed,
                                 const std::string& description) {
  Document(key, "string", default_value, "", "one of: " + JoinNames(allowed), description);
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return default_value;
  if (value->kind() != ConfigValue::Kind::kScalar ||
      std::find(allowed.begin(), allowed.end(), value->scalar()) == allowed.end()) {
    Fail(*value, key, "unknown value '" + value->ToFlowText() + "'; allowed: " + JoinNames(allowed));
  }
  return value->scalar();
}

std::string ConfigReader::RequiredChoice(const std::string& key,
                                         const std::vector<std::string>& allowed,
                                         const std::string& description) {
  Document(key, "string", "", "", "one of: " + JoinNames(allowed), description + " (required)");
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) {
    if (schema_ && section_ == nullptr) return allowed.empty() ? std::string() : allowed.front();
    throw ConfigError(location().ToString() + ": " + path_ + "." + key +
                      " is required; allowed: " + JoinNames(allowed));
  }
  if (value->kind() != ConfigValue::Kind::kScalar ||
      std::find(allowed.begin(), allowed.end(), value->scalar()) == allowed.end()) {
    Fail(*value, key,
         "unknown " + path_ + " type '" + value->ToFlowText() + "'; allowed: " + JoinNames(allowed));
  }
  return value->scalar();
}

bool ConfigReader::Has(const std::string& key) const {
  const ConfigValue* value = section_ ? section_->Find(key) : nullptr;
  return value && !value->is_null();
}

ConfigReader ConfigReader::Section(const std::string& key, const std::string& description) {
  Document(key, "map", "", "", "", description);
  const ConfigValue* value = Lookup(key);
  return ConfigReader(value, path_ + "." + key, schema_);
}

std::vector<ConfigReader::ScalarEntry> ConfigReader::ScalarMap(const std::string& key,
                                                               const std::string& description) {
  Document(key, "map", "", "", "", description);
  std::vector<ScalarEntry> entries;
  const ConfigValue* value = Lookup(key);
  if (value == nullptr) return entries;
  if (!value->is_map()) Fail(*value, key, "expected a map of options, got '" + value->ToFlowText() + "'");
  for (const auto& [name, item] : value->members()) {
    if (item.kind() != ConfigValue::Kind::kScalar) {
      Fail(item, key + "." + name, "expected a scalar value, got '" + item.ToFlowText() + "'");
    }
    entries.push_back({name, item.scalar(), item.location()});
  }
  return entries;
}

void ConfigReader::Invalid(const std::string& why) const {
  throw ConfigError(location().ToString() + ": " + path_ + ": " + why);
}

void ConfigReader::Finish() const {
  if (section_ == nullptr || !section_->is_map()) return;
  for (const auto& [key, value] : section_->members()) {
    if (std::find(read_keys_.begin(), read_keys_.end(), key) == read_keys_.end()) {
      std::vector<std::string> allowed = read_keys_;
      std::sort(allowed.begin(), allowed.end());
      allowed.erase(std::unique(allowed.begin(), allowed.end()), allowed.end());
      throw ConfigError(value.location().ToString() + ": unknown key '" + key + "' in " + path_ +
                        "; allowed: " + JoinNames(allowed));
    }
  }
}

}  // namespace trajlab
