#include "apps/yaml_fields.h"

#include "io/input_error.h"
#include "io/number_text.h"

namespace boresight::apps {
namespace {

int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

}  // namespace

void YamlFields::Fail(const YAML::Node& node, const std::string& key,
                      const std::string& reason) const {
  throw InputError(source_, LineOf(node), FullKey(key), reason);
}

void YamlFields::Double(const std::string& key, double* field) {
  setters_[key] = [this, key, field](const YAML::Node& node) {
    std::string reason;
    if (!node.IsScalar() || !ParseFiniteDouble(node.Scalar(), field, &reason)) {
      Fail(node, key, node.IsScalar() ? reason : "expected a number");
    }
  };
}

void YamlFields::Int(const std::string& key, int* field) {
  setters_[key] = [this, key, field](const YAML::Node& node) {
    std::string reason;
    if (!node.IsScalar() || !ParseInt(node.Scalar(), field, &reason)) {
      Fail(node, key, node.IsScalar() ? reason : "expected an integer");
    }
  };
}

void YamlFields::Bool(const std::string& key, bool* field) {
  setters_[key] = [this, key, field](const YAML::Node& node) {
    const std::string text = node.IsScalar() ? node.Scalar() : "";
    if (text == "true") {
      *field = true;
    } else if (text == "false") {
      *field = false;
    } else {
      Fail(node, key, "expected true or false, got '" + text + "'");
    }
  };
}

void YamlFields::String(const std::string& key, std::string* field) {
  setters_[key] = [this, key, field](const YAML::Node& node) {
    if (!node.IsScalar()) Fail(node, key, "expected a string");
    *field = node.Scalar();
  };
}

void YamlFields::StringList(const std::string& key, std::vector<std::string>* field) {
  setters_[key] = [this, key, field](const YAML::Node& node) {
    field->clear();
    if (node.IsScalar()) {
      *field = SplitList(node.Scalar());
      return;
    }
    if (!node.IsSequence()) Fail(node, key, "expected a list");
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) Fail(item, key, "expected a list of strings");
      field->push_back(item.Scalar());
    }
  };
}

void YamlFields::Mapping(const std::string& key,
                         std::function<void(const YAML::Node&, const std::string&)> read) {
  setters_[key] = [this, key, read](const YAML::Node& node) {
    if (!node.IsMap()) Fail(node, key, "expected a mapping");
    read(node, FullKey(key));
  };
}

void YamlFields::Apply(const YAML::Node& node) const {
  if (node.IsNull()) return;
  if (!node.IsMap()) Fail(node, "", "expected a mapping of keys");
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const auto setter = setters_.find(key);
    if (setter == setters_.end()) {
      std::string known;
      for (const auto& [name, unused] : setters_) known += (known.empty() ? "" : ", ") + name;
      Fail(entry.first, key, "unknown key (known: " + known + ")");
    }
    setter->second(entry.second);
  }
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  const auto flush = [&] {
    const size_t begin = item.find_first_not_of(" \t");
    const size_t end = item.find_last_not_of(" \t");
    if (begin != std::string::npos) items.push_back(item.substr(begin, end - begin + 1));
    item.clear();
  };
  for (char c : text) {
    if (c == ',') {
      flush();
    } else {
      item += c;
    }
  }
  flush();
  return items;
}

}  // namespace boresight::apps
