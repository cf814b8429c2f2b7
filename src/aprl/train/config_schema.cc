#include "aprl/train/config_schema.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "aprl/core/error.h"

namespace aprl {
namespace {

// Shortest text that reads back to the same double, always with a decimal point or exponent.
std::string FormatDouble(double v) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  std::string s(buffer, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string FormatNode(const toml::node& value) {
  std::ostringstream out;
  value.visit([&out](const auto& v) { out << v; });
  return out.str();
}

std::string RangeText(double min, double max) {
  return "a number in [" + FormatDouble(min) + ", " + FormatDouble(max) + "]";
}

std::optional<double> AsNumber(const toml::node& value) {
  if (auto i = value.value_exact<int64_t>()) return static_cast<double>(*i);
  if (auto d = value.value_exact<double>()) return *d;
  return std::nullopt;
}

// Levenshtein distance, for "did you mean" suggestions.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string Section(const std::string& key) { return key.substr(0, key.find('.')); }
std::string Name(const std::string& key) { return key.substr(key.find('.') + 1); }

}  // namespace

void ConfigSchema::Add(Entry entry) {
  if (Find(entry.key) != nullptr) throw std::logic_error("config key registered twice: " + entry.key);
  entries_.push_back(std::move(entry));
}

void ConfigSchema::AddDouble(const std::string& key, double* field, double min, double max,
                             const std::string& help) {
  Add({key, help, RangeText(min, max),
       [=](const toml::node& value) -> std::string {
         auto v = AsNumber(value);
         if (!v) return "has the wrong type";
         if (!(*v >= min && *v <= max)) return "is out of range";
         *field = *v;
         return "";
       },
       [=] { return FormatDouble(*field); }});
}

void ConfigSchema::AddInt(const std::string& key, int* field, int min, int max, const std::string& help) {
  Add({key, help, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
       [=](const toml::node& value) -> std::string {
         auto v = value.value_exact<int64_t>();
         if (!v) return "has the wrong type";
         if (*v < min || *v > max) return "is out of range";
         *field = static_cast<int>(*v);
         return "";
       },
       [=] { return std::to_string(*field); }});
}

void ConfigSchema::AddBool(const std::string& key, bool* field, const std::string& help) {
  Add({key, help, "true or false",
       [=](const toml::node& value) -> std::string {
         auto v = value.value_exact<bool>();
         if (!v) return "has the wrong type";
         *field = *v;
         return "";
       },
       [=] { return std::string(*field ? "true" : "false"); }});
}

void ConfigSchema::AddString(const std::string& key, std::string* field, std::vector<std::string> choices,
                             const std::string& help) {
  std::string allowed = "a string";
  if (!choices.empty()) {
    allowed = "one of";
    for (const auto& c : choices) allowed += " \"" + c + "\"";
  }
  Add({key, help, allowed,
       [=](const toml::node& value) -> std::string {
         auto v = value.value_exact<std::string>();
         if (!v) return "has the wrong type";
         if (!choices.empty() && std::find(choices.begin(), choices.end(), *v) == choices.end()) {
           return "is not allowed";
         }
         *field = *v;
         return "";
       },
       [=] { return FormatNode(toml::value<std::string>(*field)); }});
}

void ConfigSchema::AddDoubleArray3(const std::string& key, std::array<double, 3>* field, double min,
                                   double max, const std::string& help) {
  Add({key, help, "a list of 3 numbers, each in [" + FormatDouble(min) + ", " + FormatDouble(max) + "]",
       [=](const toml::node& value) -> std::string {
         const toml::array* list = value.as_array();
         if (list == nullptr || list->size() != 3) return "has the wrong type";
         std::array<double, 3> parsed;
         for (size_t i = 0; i < 3; ++i) {
           auto v = AsNumber(*list->get(i));
           if (!v) return "has the wrong type";
           if (!(*v >= min && *v <= max)) return "is out of range";
           parsed[i] = *v;
         }
         *field = parsed;
         return "";
       },
       [=] {
         return "[" + FormatDouble((*field)[0]) + ", " + FormatDouble((*field)[1]) + ", " +
                FormatDouble((*field)[2]) + "]";
       }});
}

void ConfigSchema::AddIntList(const std::string& key, std::vector<int>* field, int min, int max,
                              const std::string& help) {
  Add({key, help,
       "a list of 1 to 8 integers, each in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
       [=](const toml::node& value) -> std::string {
         const toml::array* list = value.as_array();
         if (list == nullptr || list->empty() || list->size() > 8) return "has the wrong type";
         std::vector<int> parsed;
         for (const toml::node& item : *list) {
           auto v = item.value_exact<int64_t>();
           if (!v) return "has the wrong type";
           if (*v < min || *v > max) return "is out of range";
           parsed.push_back(static_cast<int>(*v));
         }
         *field = parsed;
         return "";
       },
       [=] {
         std::string s = "[";
         for (size_t i = 0; i < field->size(); ++i) s += (i ? ", " : "") + std::to_string((*field)[i]);
         return s + "]";
       }});
}

const ConfigSchema::Entry* ConfigSchema::Find(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

bool ConfigSchema::Contains(const std::string& key) const { return Find(key) != nullptr; }

std::string ConfigSchema::ClosestKey(const std::string& key) const {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const Entry& e : entries_) {
    // A right (or nearly right) name in the wrong section is the likeliest slip, so it counts as close.
    size_t d = EditDistance(key, e.key);
    d = std::min(d, EditDistance(Name(key), Name(e.key)) + 1);
    if (d < best_distance) {
      best_distance = d;
      best = e.key;
    }
  }
  return best;
}

void ConfigSchema::Set(const std::string& key, const toml::node& value, const std::string& origin) const {
  const Entry* entry = Find(key);
  if (entry == nullptr) {
    // The same name in several sections (each learner's utd, ...): all of them are candidates.
    std::string candidates;
    for (const Entry& e : entries_) {
      if (Name(e.key) == Name(key)) candidates += (candidates.empty() ? "'" : "' or '") + e.key;
    }
    candidates = candidates.empty() ? "'" + ClosestKey(key) + "'" : candidates + "'";
    throw InputError(origin + ": unknown config key '" + key + "'; did you mean " + candidates + "?");
  }
  const std::string problem = entry->set(value);
  if (!problem.empty()) {
    throw InputError(origin + ": " + key + " = " + FormatNode(value) + " " + problem + "; allowed: " +
                     entry->allowed + " (" + entry->help + ")");
  }
}

void ConfigSchema::Apply(const toml::table& document, const std::string& origin) const {
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& table,
                                                                         const std::string& prefix) {
    for (auto&& [name, node] : table) {
      const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
      if (const toml::table* sub = node.as_table(); sub != nullptr && !Contains(key)) {
        walk(*sub, key);
      } else {
        Set(key, node, origin);
      }
    }
  };
  walk(document, "");
}

std::string ConfigSchema::ToToml() const {
  std::string out;
  std::string section;
  for (const Entry& e : entries_) {
    if (Section(e.key) != section) {
      section = Section(e.key);
      out += (out.empty() ? "[" : "\n[") + section + "]\n";
    }
    std::string line = Name(e.key) + " = " + e.format();
    line.resize(std::max<size_t>(line.size() + 2, 40), ' ');
    out += line + "# " + e.help + "\n";
  }
  return out;
}

}  // namespace aprl
