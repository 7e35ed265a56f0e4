#include "common/Config.hpp"

#include "common/Error.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fsi::common {

namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

std::string parentOf(const std::string& key) {
  const auto pos = key.rfind('.');
  return pos == std::string::npos ? std::string() : key.substr(0, pos);
}

/// Shortest text (at most 17 significant digits) that reads back as exactly `v`.
std::string formatDouble(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// A TOML basic string: quoted, with quotes, backslashes and control characters escaped.
std::string tomlString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

/// A TOML key: bare when it may be, quoted otherwise.
std::string tomlKey(const std::string& k) {
  const bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
  return bare ? k : tomlString(k);
}

/// A value recorded in a resolved configuration, in TOML syntax; reals with 17 significant
/// digits, so that the text reads back as exactly the same double.
std::string tomlValue(const toml::node& v) {
  if (auto d = v.value_exact<double>()) {
    if (std::isnan(*d)) return "nan";
    if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
    std::string text = formatDouble(*d);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  if (auto i = v.value_exact<int64_t>()) return std::to_string(*i);
  if (auto b = v.value_exact<bool>()) return *b ? "true" : "false";
  if (auto str = v.value_exact<std::string>()) return tomlString(*str);
  if (const auto* array = v.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) out += (i ? ", " : "") + tomlValue(*array->get(i));
    return out + "]";
  }
  return "?"; // dates, times and tables are never recorded
}

/// Writes `table` as TOML: its values, then its sub-tables under [path] headers.
void writeToml(std::ostream& out, const toml::table& table, const std::string& path) {
  for (const auto& [k, v] : table)
    if (!v.is_table()) out << tomlKey(std::string(k.str())) << " = " << tomlValue(v) << "\n";
  for (const auto& [k, v] : table) {
    if (!v.is_table()) continue;
    const std::string sub = (path.empty() ? "" : path + ".") + tomlKey(std::string(k.str()));
    const auto& t = *v.as_table();
    const bool hasValues = std::any_of(t.begin(), t.end(), [](const auto& kv) { return !kv.second.is_table(); });
    if (hasValues) out << "\n[" << sub << "]\n";
    writeToml(out, t, sub);
  }
}

std::string leafOf(const std::string& key) {
  const auto pos = key.rfind('.');
  return pos == std::string::npos ? key : key.substr(pos + 1);
}

std::string typeName(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::string: return "a string";
  case toml::node_type::integer: return "an integer";
  case toml::node_type::floating_point: return "a real number";
  case toml::node_type::boolean: return "a boolean";
  case toml::node_type::array: return "an array";
  case toml::node_type::table: return "a table";
  default: return "a date/time";
  }
}

void collectLeaves(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) collectLeaves(*sub, key, out);
    else out.push_back(key);
  }
}

} // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (minExclusive ? !(v > min) : !(v >= min)) return false;
  if (maxExclusive ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool hasMin = std::isfinite(min), hasMax = std::isfinite(max);
  std::ostringstream out;
  out.precision(10);
  if (hasMin && hasMax)
    out << "in " << (minExclusive ? "(" : "[") << min << ", " << max << (maxExclusive ? ")" : "]");
  else if (hasMin)
    out << (minExclusive ? "> " : ">= ") << min;
  else if (hasMax)
    out << (maxExclusive ? "< " : "<= ") << max;
  else
    out << "any finite number";
  return out.str();
}

struct Config::Impl {
  std::filesystem::path file;
  toml::table root;
  mutable std::set<std::string> known;      // every key asked for
  mutable toml::table resolved;             // every value used, defaults included
  mutable std::map<std::string, std::filesystem::path> inputs; // keys read by existingFile()

  const toml::node* find(const std::string& key) const {
    const toml::node* node = &root;
    for (const auto& part : splitKey(key)) {
      const auto* table = node->as_table();
      if (!table) return nullptr;
      node = table->get(part);
      if (!node) return nullptr;
    }
    return node;
  }

  template <class T> void record(const std::string& key, T&& value) const {
    known.insert(key);
    toml::table* table = &resolved;
    const auto parts = splitKey(key);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      auto* node = table->get(parts[i]);
      if (!node) {
        table->insert(parts[i], toml::table{});
        node = table->get(parts[i]);
      }
      table = node->as_table();
    }
    table->insert_or_assign(parts.back(), std::forward<T>(value));
  }
};

Config::Config() : impl_(std::make_unique<Impl>()) {}
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;
Config::~Config() = default;

/// Describes the first control character of `text` (newline, tab, ...), "" when there is none.
static std::string controlCharacterIn(const std::string& text) {
  for (unsigned char ch : text) {
    if (ch >= 0x20 && ch != 0x7f) continue;
    switch (ch) {
    case '\n': return "a newline";
    case '\r': return "a carriage return";
    case '\t': return "a tab";
    default: return concat("the control character 0x", std::hex, static_cast<int>(ch));
    }
  }
  return "";
}

/// Where `text` holds a character that is not ASCII in a place other than a comment or a
/// one-line string value: "line L" or "" when there is none. The TOML parser in use (toml++ 3.3)
/// reaches undefined behaviour (code marked unreachable) when it tests such a character for
/// whitespace, which it does wherever it is not inside a comment or a string; so text with such
/// characters is accepted only where that certainly is the case: in a line that is a comment,
/// in the comment of a line whose code holds no quote, and in the string of a line
/// `key = "string"` or `key = 'string'` (with a comment or not). Multi-line strings are refused
/// altogether then. Text without such characters is not restricted.
static std::string misplacedNonAscii(const std::string& text) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; })) return "";
  if (text.find("\"\"\"") != std::string::npos || text.find("'''") != std::string::npos)
    return "a multi-line string in text with characters that are not ASCII (such text may hold one-line strings only)";
  auto ascii = [](std::string_view v) {
    return std::all_of(v.begin(), v.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
  };
  auto isKeyChar = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ' ' || c == '\t';
  };
  long lineNo = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line(text.data() + start, end - start);
    ++lineNo;
    start = end + 1;
    if (ascii(line)) continue;
    std::size_t i = 0;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < line.size() && line[i] == '#') continue; // a comment line
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos && ascii(line.substr(0, hash)) &&
        line.substr(0, hash).find_first_of("\"'") == std::string_view::npos)
      continue; // code without quotes, then a comment
    // key = "string" or key = 'string', then blanks and maybe a comment
    const std::size_t eq = line.find('=');
    bool plainValue = eq != std::string_view::npos && eq > i &&
                      std::all_of(line.begin() + i, line.begin() + eq, isKeyChar);
    std::size_t j = eq + 1;
    if (plainValue) {
      while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
      plainValue = j < line.size() && (line[j] == '"' || line[j] == '\'');
    }
    if (plainValue) {
      const char quote = line[j];
      std::size_t k = j + 1;
      while (k < line.size() && line[k] != quote) k += (quote == '"' && line[k] == '\\') ? 2 : 1;
      plainValue = k < line.size();
      ++k;
      while (plainValue && k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
      plainValue = plainValue && (k == line.size() || line[k] == '#' || line[k] == '\r');
    }
    if (!plainValue)
      return concat("line ", lineNo, ": a character that is not ASCII outside a comment or a one-line string value "
                    "(key = \"...\"); accepted only there");
  }
  return "";
}

/// True for text that can only be meant as a number (digits, a sign or a decimal point first).
static bool looksNumeric(const std::string& text) {
  if (text.empty()) return false;
  const char c = text[0];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

static void applyOverride(toml::table& root, const std::string& text, const std::filesystem::path& file) {
  const std::string control = controlCharacterIn(text);
  FSI_CHECK(control.empty(), "--set ", tomlString(text), ": holds ", control,
            "; accepted: one section.key=value on a single line (give one --set per key)");
  const auto eq = text.find('=');
  FSI_CHECK(eq != std::string::npos && eq > 0,
            "--set ", text, ": expected section.key=value (for example --set time.dt=1e-5)");
  const std::string key = text.substr(0, eq);
  const std::string valueText = text.substr(eq + 1);
  const auto parts = splitKey(key);
  FSI_CHECK(parts.size() >= 2 && std::none_of(parts.begin(), parts.end(), [](auto& p) { return p.empty(); }),
            "--set ", text, ": the key must name a section and a key, such as time.dt");
  toml::table parsed;
  bool valid = false;
  std::string problem = "a character that is not ASCII outside quotes";
  if (misplacedNonAscii("v = " + valueText).empty()) {
    try {
      parsed = toml::parse("v = " + valueText);
      valid = true;
    } catch (const toml::parse_error& e) {
      problem = std::string(e.description());
    }
  }
  if (!valid) {
    // A value that starts like a number and does not parse is a bad number (1e400 is out of the
    // range of a double, 1.2.3 is malformed), not a bare word.
    FSI_CHECK(!looksNumeric(valueText), "--set ", text, ": ", valueText, " is not a valid number (TOML: ", problem,
              "); accepted: a finite number within +-1.8e308");
    parsed = toml::table{};
    parsed.insert("v", valueText); // bare word: a string
  }
  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* node = table->get(parts[i]);
    if (!node) {
      table->insert(parts[i], toml::table{});
      node = table->get(parts[i]);
    }
    FSI_CHECK(node->is_table(), file.string(), ": --set ", text, ": ", parts[i], " is not a section");
    table = node->as_table();
  }
  table->insert_or_assign(parts.back(), *parsed.get("v"));
}

/// Explains why `file` cannot be read as a case file; "" when it is a regular file.
static std::string notACaseFile(const std::filesystem::path& file) {
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(st))
    return "no such case file (give a case folder holding case.toml, or the path of a .toml file)";
  if (std::filesystem::is_regular_file(st)) return "";
  if (std::filesystem::is_directory(st)) return "is a folder, not a case file (a case folder must hold case.toml)";
  if (std::filesystem::is_fifo(st)) return "is a FIFO (named pipe), not a case file; give a regular .toml file";
  return "is not a regular file (a device or socket); give a regular .toml file";
}

Config Config::load(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string problem = notACaseFile(file);
  FSI_CHECK(problem.empty(), file.string(), ": ", problem);
  Config config;
  config.impl_->file = std::filesystem::absolute(file).lexically_normal();
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  FSI_CHECK(!in.bad(), file.string(), ": cannot read the case file");
  try {
    const std::string where = misplacedNonAscii(text.str());
    FSI_CHECK(where.empty(), file.string(), ": ", where);
    config.impl_->root = toml::parse(text.str(), file.string());
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw Error(concat(file.string(), ":", where.line, ":", where.column, ": TOML syntax error: ", e.description()));
  }
  for (const auto& o : overrides) applyOverride(config.impl_->root, o, file);
  return config;
}

Config Config::fromString(const std::string& text, const std::filesystem::path& file,
                          const std::vector<std::string>& overrides) {
  Config config;
  config.impl_->file = std::filesystem::absolute(file).lexically_normal();
  const std::string misplaced = misplacedNonAscii(text);
  FSI_CHECK(misplaced.empty(), file.string(), ": ", misplaced);
  try {
    config.impl_->root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw Error(concat(file.string(), ":", where.line, ":", where.column, ": TOML syntax error: ", e.description()));
  }
  for (const auto& o : overrides) applyOverride(config.impl_->root, o, file);
  return config;
}

std::string Config::where(const std::string& key) const {
  const std::string parent = parentOf(key);
  return concat(impl_->file.string(), ": ", parent.empty() ? "" : "[" + parent + "] ", leafOf(key));
}

double Config::real(const std::string& key, std::optional<double> def, Range range, const std::string& unit) const {
  const toml::node* node = impl_->find(key);
  const std::string u = unit.empty() ? "" : " " + unit;
  double value;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: a real number ", range.describe(), u, " is required");
    value = *def;
  } else if (auto v = node->value_exact<double>()) {
    value = *v;
  } else if (auto i = node->value_exact<int64_t>()) {
    value = static_cast<double>(*i);
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": a real number ", range.describe(), u,
                       " is accepted"));
  }
  FSI_CHECK(std::isfinite(value) && range.contains(value), where(key), " = ", value,
            " is out of range: accepted values are ", range.describe(), u);
  impl_->record(key, value);
  return value;
}

long Config::integer(const std::string& key, std::optional<long> def, Range range) const {
  const toml::node* node = impl_->find(key);
  long value;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: an integer ", range.describe(), " is required");
    value = *def;
  } else if (auto i = node->value_exact<int64_t>()) {
    value = static_cast<long>(*i);
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": an integer ", range.describe(), " is accepted"));
  }
  FSI_CHECK(range.contains(static_cast<double>(value)), where(key), " = ", value,
            " is out of range: accepted values are ", range.describe());
  impl_->record(key, static_cast<int64_t>(value));
  return value;
}

bool Config::boolean(const std::string& key, std::optional<bool> def) const {
  const toml::node* node = impl_->find(key);
  bool value;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: true or false is required");
    value = *def;
  } else if (auto b = node->value_exact<bool>()) {
    value = *b;
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": true or false is accepted"));
  }
  impl_->record(key, value);
  return value;
}

static std::string joinChoices(const std::vector<std::string>& choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", \"" : "\"") + choices[i] + "\"";
  return s;
}

std::string Config::text(const std::string& key, std::optional<std::string> def,
                         const std::vector<std::string>& choices) const {
  const toml::node* node = impl_->find(key);
  const std::string accepted = choices.empty() ? "a string" : "one of " + joinChoices(choices);
  std::string value;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: ", accepted, " is required");
    value = *def;
  } else if (auto s = node->value_exact<std::string>()) {
    value = *s;
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": ", accepted, " is accepted"));
  }
  FSI_CHECK(choices.empty() || std::find(choices.begin(), choices.end(), value) != choices.end(), where(key),
            " = \"", value, "\" is not known: accepted values are ", joinChoices(choices));
  impl_->record(key, value);
  return value;
}

std::filesystem::path Config::existingFile(const std::string& key, std::optional<std::string> def) const {
  const toml::node* node = impl_->find(key);
  std::string value;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: the path of a file is required");
    value = *def;
  } else if (auto s = node->value_exact<std::string>()) {
    value = *s;
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": the path of a file (a string) is accepted"));
  }
  std::filesystem::path path(value);
  if (path.is_relative()) path = caseDir() / path;
  path = path.lexically_normal();
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  FSI_CHECK(std::filesystem::exists(st), where(key), " = \"", value, "\": no such file (looked for ", path.string(), ")");
  FSI_CHECK(std::filesystem::is_regular_file(st), where(key), " = \"", value, "\": ", path.string(), " is ",
            std::filesystem::is_directory(st) ? "a folder" : std::filesystem::is_fifo(st) ? "a FIFO (named pipe)"
                                                                                         : "not a regular file",
            "; accepted: the path of a regular file");
  impl_->record(key, path.string());
  impl_->inputs[key] = path;
  return path;
}

std::vector<double> Config::reals(const std::string& key, std::optional<std::vector<double>> def, Range range,
                                  std::size_t size) const {
  const toml::node* node = impl_->find(key);
  const std::string shape = size ? concat("an array of ", size, " real numbers") : std::string("an array of real numbers");
  std::vector<double> values;
  if (!node) {
    FSI_CHECK(def.has_value(), where(key), " is missing: ", shape, " ", range.describe(), " is required");
    values = *def;
  } else if (const auto* array = node->as_array()) {
    for (const auto& item : *array) {
      if (auto v = item.value_exact<double>()) values.push_back(*v);
      else if (auto i = item.value_exact<int64_t>()) values.push_back(static_cast<double>(*i));
      else throw Error(concat(where(key), " holds ", typeName(item), ": ", shape, " is accepted"));
    }
  } else {
    throw Error(concat(where(key), " is ", typeName(*node), ": ", shape, " is accepted"));
  }
  FSI_CHECK(size == 0 || values.size() == size, where(key), " has ", values.size(), " values: ", shape,
            " is accepted");
  toml::array record;
  for (double v : values) {
    FSI_CHECK(std::isfinite(v) && range.contains(v), where(key), " holds ", v,
              ", out of range: accepted values are ", range.describe());
    record.push_back(v);
  }
  impl_->record(key, std::move(record));
  return values;
}

bool Config::has(const std::string& key) const { return impl_->find(key) != nullptr; }

std::vector<std::string> Config::subsections(const std::string& section) const {
  std::vector<std::string> names;
  const toml::node* node = impl_->find(section);
  if (!node) return names;
  FSI_CHECK(node->is_table(), where(section), " must be a section (table)");
  for (const auto& [k, v] : *node->as_table())
    if (v.is_table()) names.emplace_back(k.str());
  return names;
}

std::vector<std::string> Config::keys(const std::string& section) const {
  std::vector<std::string> names;
  const toml::node* node = impl_->find(section);
  if (!node) return names;
  FSI_CHECK(node->is_table(), where(section), " must be a section (table)");
  for (const auto& [k, v] : *node->as_table())
    if (!v.is_table()) names.emplace_back(k.str());
  return names;
}

void Config::rejectUnknown(const std::vector<std::string>& sections) const {
  std::vector<std::string> leaves;
  collectLeaves(impl_->root, "", leaves);
  for (const auto& key : leaves) {
    if (impl_->known.count(key)) continue;
    const bool inScope = sections.empty() || std::any_of(sections.begin(), sections.end(), [&](const std::string& s) {
                           return key == s || key.rfind(s + ".", 0) == 0;
                         });
    if (!inScope) continue;
    const std::string parent = parentOf(key);
    std::vector<std::string> accepted;
    for (const auto& k : impl_->known)
      if (parentOf(k) == parent) accepted.push_back(leafOf(k));
    if (accepted.empty()) {
      std::set<std::string> sectionsKnown;
      for (const auto& k : impl_->known) sectionsKnown.insert(parentOf(k));
      std::string list;
      for (const auto& s : sectionsKnown)
        if (!s.empty()) list += (list.empty() ? "[" : ", [") + s + "]";
      throw Error(concat(where(key), ": unknown key in an unknown section; accepted sections are ", list));
    }
    std::string list;
    for (const auto& a : accepted) list += (list.empty() ? "" : ", ") + a;
    throw Error(concat(where(key), ": unknown key; accepted keys here are ", list));
  }
}

const std::filesystem::path& Config::file() const { return impl_->file; }

std::filesystem::path Config::caseDir() const { return impl_->file.parent_path(); }

const std::map<std::string, std::filesystem::path>& Config::inputFiles() const { return impl_->inputs; }

namespace {
/// "section.key = value" of every leaf of `table`, keys dotted, values in TOML syntax.
void flatten(const toml::table& table, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key, out);
      continue;
    }
    out[key] = tomlValue(v);
  }
}

bool ignored(const std::string& key, const std::vector<std::string>& prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) {
    return key == p || key.rfind(p + ".", 0) == 0;
  });
}
} // namespace

std::optional<std::string> Config::differenceFrom(const std::string& otherResolved,
                                                  const std::vector<std::string>& ignore) const {
  auto all = differencesFrom(otherResolved, ignore);
  if (all.empty()) return std::nullopt;
  return std::move(all.front());
}

std::vector<std::string> Config::differencesFrom(const std::string& otherResolved,
                                                 const std::vector<std::string>& ignore) const {
  toml::table other;
  try {
    other = toml::parse(otherResolved);
  } catch (const toml::parse_error& e) {
    return {concat("the recorded configuration does not parse: ", e.description())};
  }
  std::map<std::string, std::string> mine, theirs;
  flatten(impl_->resolved, "", mine);
  flatten(other, "", theirs);
  auto section = [](const std::string& key) {
    const std::string parent = parentOf(key);
    return (parent.empty() ? "" : "[" + parent + "] ") + leafOf(key);
  };
  std::vector<std::string> found;
  for (const auto& [key, value] : mine) {
    if (ignored(key, ignore)) continue;
    const auto it = theirs.find(key);
    if (it == theirs.end()) found.push_back(concat(section(key), " = ", value, " now, not set in the recorded configuration"));
    else if (it->second != value) found.push_back(concat(section(key), " = ", value, " now, ", it->second, " recorded"));
  }
  for (const auto& [key, value] : theirs)
    if (!ignored(key, ignore) && !mine.count(key))
      found.push_back(concat(section(key), " = ", value, " recorded, not set now"));
  return found;
}

std::string Config::resolvedToml() const {
  std::ostringstream out;
  writeToml(out, impl_->resolved, "");
  return out.str();
}

} // namespace fsi::common
