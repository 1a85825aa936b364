// The registry every built-in registers itself in: listing order, duplicate
// names, and entries that never move once handed out.
#include <catch2/catch.hpp>

#include <string>

#include "core/params/registry.hpp"

using namespace sarbench;

namespace {
struct Named {
  std::string name;
};
Named b() { return {"b"}; }
Named a() { return {"a"}; }
Named c() { return {"c"}; }
}  // namespace

TEST_CASE("registry: built-ins by rank then name, whatever the order they register in; late ones appended", "[registry]") {
  Registry<Named> r("thing");
  r.add_builtin(2, c);
  r.add_builtin(1, b);
  r.add_builtin(2, a);
  CHECK(r.names() == std::vector<std::string>{"b", "a", "c"});
  const Named* first = r.find("b");
  REQUIRE(first != nullptr);
  // A built-in after the first read: appended, the earlier entries in place.
  Registry<Named>::Make late = [] { return Named{"0late"}; };
  r.add_builtin(0, late);
  CHECK(r.names() == std::vector<std::string>{"b", "a", "c", "0late"});
  CHECK(r.find("b") == first);
  CHECK_THROWS_AS(r.add_builtin(5, a), std::logic_error);
  CHECK(r.find("none") == nullptr);
}

TEST_CASE("registry: a name registered twice as a built-in is refused when the registry is read", "[registry]") {
  Registry<Named> r("thing");
  r.add_builtin(1, a);
  r.add_builtin(3, a);
  CHECK_THROWS_AS(r.names(), std::logic_error);
}
