// Reading option structs from YAML: each key of a mapping is bound to one field, keys equal the
// field names, and an unknown key is an error naming the file, line and key.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace boresight::apps {

// Binds YAML keys of one mapping to setters.
class YamlFields {
 public:
  YamlFields(std::string source, std::string prefix)
      : source_(std::move(source)), prefix_(std::move(prefix)) {}

  void Double(const std::string& key, double* field);
  void Int(const std::string& key, int* field);
  void Bool(const std::string& key, bool* field);
  void String(const std::string& key, std::string* field);
  void StringList(const std::string& key, std::vector<std::string>* field);
  // A nested mapping handled by `read` (which gets the node and the key's full name).
  void Mapping(const std::string& key,
               std::function<void(const YAML::Node&, const std::string&)> read);

  // Applies `node` (a mapping) to the bound fields; throws InputError for unknown keys, wrong types
  // and a node that is not a mapping.
  void Apply(const YAML::Node& node) const;

  // Throws an InputError at `node`'s line for `key` with `reason`.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& reason) const;

  const std::string& source() const { return source_; }

 private:
  std::string FullKey(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  std::string source_;
  std::string prefix_;
  std::map<std::string, std::function<void(const YAML::Node&)>> setters_;
};

// Comma-separated list ("f,cx,cy") into its trimmed, non-empty items.
std::vector<std::string> SplitList(const std::string& text);

}  // namespace boresight::apps
