#pragma once
// A registry of named entries (patterns, planners, world generators, or
// anything else with a `name`): built-ins register themselves beside their
// code with a static registrar object, plugins at run time.
//
//   // core/coverage/my_pattern.cpp: nothing else to touch
//   PatternEntry my_pattern_entry() { return {"my_pattern", ...}; }
//   static const BuiltInPattern kRegistered{900, my_pattern_entry};
//
// The registry is constructed on first use (a function-local static in its
// accessor, e.g. pattern_registry()), so a registrar in any translation
// unit may run first. A registrar stores only its rank and function: the
// entries are made when the registry is first read, after every static
// initialiser of the library has run, so that an entry may use another
// file's constants. Built-ins are listed by rank, then by name, never in
// link order; registrations (plugins) follow in the order they were made.
// Registrars in a static archive are dropped with their unreferenced object
// file: use this in libsarbench_core.so (shared) or reference the file.
#include <algorithm>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace sarbench {

template <class Entry>
class Registry {
 public:
  using Make = Entry (*)();

  // `kind` names an entry in messages ("pattern", "planner", ...).
  explicit Registry(const char* kind) : kind_(kind) {}
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  const char* kind() const { return kind_; }

  // A built-in (called by a BuiltIn registrar during static initialisation).
  // `rank` orders the listing: lower first, ties by name (one registered
  // after the first read is appended).
  void add_builtin(int rank, Make make) {
    if (made_) {
      insert_builtin(make());
    } else {
      pending_.push_back({rank, make});
    }
  }

  // Built-ins first (by rank, then name), then registrations in order.
  // Entries never move once read (a deque, appended at its end), so pointers
  // to them stay valid after a registration. Thread-safe to read.
  const std::deque<Entry>& entries() {
    std::call_once(once_, [this] { make_builtins(); });
    return entries_;
  }
  // For a registration helper that appends (append_registration): built-ins
  // already made.
  std::deque<Entry>& entries_for_append() {
    entries();
    return entries_;
  }

  const Entry* find(const std::string& name) {
    for (const Entry& e : entries())
      if (e.name == name) return &e;
    return nullptr;
  }

  std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const Entry& e : entries()) out.push_back(e.name);
    return out;
  }

 private:
  struct Pending {
    int rank;
    Make make;
  };

  void make_builtins() {
    std::vector<std::pair<int, Entry>> made;
    for (const Pending& p : pending_) made.emplace_back(p.rank, p.make());
    pending_.clear();
    std::stable_sort(made.begin(), made.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first, a.second.name) < std::tie(b.first, b.second.name);
    });
    for (std::size_t i = 1; i < made.size(); ++i)
      if (made[i].second.name == made[i - 1].second.name)
        throw std::logic_error(std::string("built-in ") + kind_ + " '" + made[i].second.name +
                               "' is registered twice");
    for (auto& item : made) entries_.push_back(std::move(item.second));
    made_ = true;
  }

  // A built-in registered after the first read (a registrar whose static
  // initialisation ran late): appended, so that no entry already handed out
  // moves (a deque keeps references on push_back, not on insert).
  void insert_builtin(Entry entry) {
    for (const Entry& e : entries_)
      if (e.name == entry.name)
        throw std::logic_error(std::string("built-in ") + kind_ + " '" + entry.name + "' is registered twice");
    entries_.push_back(std::move(entry));
  }

  const char* kind_;
  std::vector<Pending> pending_;
  std::deque<Entry> entries_;
  std::once_flag once_;
  bool made_ = false;
};

// A static registrar: `static const BuiltIn<PatternEntry, pattern_registry>
// kRegistered{rank, make};` at namespace scope in the entry's own file.
template <class Entry, Registry<Entry>& (*registry)()>
struct BuiltIn {
  BuiltIn(int rank, typename Registry<Entry>::Make make) { registry().add_builtin(rank, make); }
};

}  // namespace sarbench
