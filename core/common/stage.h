#pragma once
// Lazy stages: "skip what a scene doesn't need".
//
// A stage is declared once, as a member `Lazy<T> x_{"name"}` of the object that owns its inputs, and
// asked for with `x_.get(key, compute)`. The key lists everything the value depends on: parameters
// (k = 16) and the versions of upstream stages. The value is computed on the first request for a key,
// cached, and recomputed only when the key changes, so changing a parameter invalidates exactly what
// lies downstream (their keys carry this stage's version, which changes on every recomputation).
// Every computation is counted under the stage's name, so a test can assert that a scene never computed
// what it never asked for, and is timed (one line with --verbose, or at normal level for long stages).
#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "core/common/log.h"

namespace ps {

// How many times each stage has been computed in this process, by name.
int stage_count(const std::string& name);
std::map<std::string, int> stage_counts();
void reset_stage_counts();
// Records one computation (used by Lazy; also by code that computes a stage-like value once by hand,
// e.g. the GL context of the renderer).
void count_stage(const std::string& name);

// A fresh version number, unique in the process.
std::uint64_t next_stage_version();

// What a stage's value depends on, as a comparable string: key.add("k", 16).add("normals", v).
class StageKey {
 public:
  StageKey() = default;
  template <class T>
  StageKey& add(const char* name, const T& value) {
    std::ostringstream s;
    s.precision(17);
    s << name << '=' << value << ';';
    text_ += s.str();
    return *this;
  }
  const std::string& str() const { return text_; }
  bool operator==(const StageKey& o) const { return text_ == o.text_; }

 private:
  std::string text_;
};

template <class T>
class Lazy {
 public:
  // capacity: how many keys are kept at once (least recently used dropped first).
  explicit Lazy(std::string name, log::Level report_at = log::Level::verbose, std::size_t capacity = 1)
      : name_(std::move(name)), report_at_(report_at), capacity_(capacity ? capacity : 1) {}

  template <class F>
  const T& get(const StageKey& key, F&& compute) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->key == key) {
        entries_.splice(entries_.begin(), entries_, it);
        version_ = entries_.front().version;
        return entries_.front().value;
      }
    }
    {
      log::ScopedTimer timer(name_, report_at_);
      entries_.push_front(Entry{key, compute(), 0});
    }
    count_stage(name_);
    entries_.front().version = next_stage_version();
    version_ = entries_.front().version;
    while (entries_.size() > capacity_) entries_.pop_back();
    return entries_.front().value;
  }

  const T& get(std::function<T()> compute) { return get(StageKey(), std::move(compute)); }

  bool ready(const StageKey& key = StageKey()) const {
    for (const auto& e : entries_)
      if (e.key == key) return true;
    return false;
  }
  bool empty() const { return entries_.empty(); }
  // Version of the value most recently returned (0 before the first computation).
  std::uint64_t version() const { return version_; }
  // Drops every cached value (frees memory; the next get recomputes).
  void purge() { entries_.clear(); version_ = 0; }
  const std::string& name() const { return name_; }

 private:
  struct Entry {
    StageKey key;
    T value;
    std::uint64_t version;
  };
  std::string name_;
  log::Level report_at_;
  std::size_t capacity_;
  std::list<Entry> entries_;
  std::uint64_t version_ = 0;
};

}  // namespace ps
