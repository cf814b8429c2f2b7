// The table of every config key: its TOML path, the settings field it sets, its allowed values and help.
// Loading walks a TOML document against this table, so unknown keys and bad values are caught by name.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace aprl {

class ConfigSchema {
 public:
  // Registers a key ("section.name") bound to a field; values outside [min, max] are rejected.
  void AddDouble(const std::string& key, double* field, double min, double max, const std::string& help);
  void AddInt(const std::string& key, int* field, int min, int max, const std::string& help);
  void AddBool(const std::string& key, bool* field, const std::string& help);
  // `choices` empty means any string.
  void AddString(const std::string& key, std::string* field, std::vector<std::string> choices,
                 const std::string& help);
  // A fixed-length list of numbers, each inside [min, max].
  void AddDoubleArray3(const std::string& key, std::array<double, 3>* field, double min, double max,
                       const std::string& help);
  // A list of 1 to 8 integers, each inside [min, max].
  void AddIntList(const std::string& key, std::vector<int>* field, int min, int max, const std::string& help);

  // Sets the bound field from a TOML value; throws InputError naming `origin`, the key and the allowed values.
  void Set(const std::string& key, const toml::node& value, const std::string& origin) const;
  // Sets every key of a TOML document; unknown keys are rejected with the closest valid key.
  void Apply(const toml::table& document, const std::string& origin) const;
  // The whole bound configuration as a commented TOML document, sections in registration order.
  std::string ToToml() const;
  // The valid key closest to `key` by edit distance.
  std::string ClosestKey(const std::string& key) const;
  bool Contains(const std::string& key) const;

 private:
  struct Entry {
    std::string key;
    std::string help;
    std::string allowed;                                   // human-readable allowed values
    std::function<std::string(const toml::node&)> set;   // returns an error text, empty on success
    std::function<std::string()> format;                  // the current value as TOML
  };
  void Add(Entry entry);
  const Entry* Find(const std::string& key) const;

  std::vector<Entry> entries_;
};

}  // namespace aprl
