#include "io/ulog/ulog_warnings.h"

namespace boresight::ulog {

WarningSink::WarningSink(ReadReport* report, int max_per_kind)
    : report_(report), max_per_kind_(max_per_kind) {}

void WarningSink::Add(const std::string& kind, const std::string& text) {
  const std::int64_t count = ++counts_[kind];
  if (count <= max_per_kind_) report_->warnings.push_back(text);
}

void WarningSink::Finish() {
  for (const auto& [kind, count] : counts_) {
    if (count > max_per_kind_) {
      report_->warnings.push_back(kind + ": " + std::to_string(count - max_per_kind_) +
                                  " more warnings of this kind not listed");
    }
  }
}

std::int64_t WarningSink::Count(const std::string& kind) const {
  const auto it = counts_.find(kind);
  return it == counts_.end() ? 0 : it->second;
}

}  // namespace boresight::ulog
