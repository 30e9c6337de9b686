#pragma once
// Strict reading of YAML maps for user files: every key must be known, every value of the right
// type and range; errors name the file, the line and the fix.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace graspgen {

class YamlMap {
 public:
  // loads path and expects a map at the top; throws Error on a missing file or bad YAML
  static YamlMap load(const std::string& path);
  // the same for YAML text (file names it in messages)
  static YamlMap parse(const std::string& text, const std::string& file);
  YamlMap(YAML::Node node, std::string file, std::string context);

  bool has(const std::string& key) const;
  // "line N" of key (or of the map when the key is absent)
  std::string where(const std::string& key = {}) const;
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

  double number(const std::string& key, double fallback, double lo, double hi);
  double requiredNumber(const std::string& key, double lo, double hi);
  long long integer(const std::string& key, long long fallback, long long lo, long long hi);
  long long requiredInteger(const std::string& key, long long lo, long long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string requiredText(const std::string& key);
  std::vector<std::string> textList(const std::string& key, const std::vector<std::string>& fallback);
  // numbers in [lo, hi]: a list [a, b] or a single number
  std::vector<double> numberList(const std::string& key, const std::vector<double>& fallback, double lo, double hi);
  // one of the choices (a text value)
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
  YamlMap map(const std::string& key);  // a nested map (empty map when absent)

  // throws for the first key present in the file that no accessor asked for
  void rejectUnknown() const;

 private:
  // the scalar at key, or nothing when the key is absent (a default YAML::Node is not 'absent')
  std::optional<YAML::Node> get(const std::string& key, const char* expected);
  YAML::Node node_;
  std::string file_, context_;
  mutable std::set<std::string> used_;
};

}  // namespace graspgen
