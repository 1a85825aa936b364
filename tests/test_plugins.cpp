// Registries open to plugins, and the SHA-256 used for plugin identities.
#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "core/coverage/pattern_registry.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/planners/rrt_planner.hpp"
#include "core/plugin/plugin.hpp"
#include "core/world/generator_registry.hpp"
#include "experiments/plugins/sha256.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

TEST_CASE("sha256 matches the FIPS 180-4 test vectors", "[plugins]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Lengths around the padding boundary (55, 56, 64 bytes).
  CHECK(sha256_hex(std::string(55, 'a')) == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  CHECK(sha256_hex(std::string(56, 'a')) == "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  CHECK(sha256_hex(std::string(64, 'a')) == "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

namespace {
std::unique_ptr<Planner> make_test_planner(const ParamValues& v) { return std::make_unique<RrtPlanner>(v.at("step"), 0.05); }
}  // namespace

TEST_CASE("planners registered at run time follow the built-ins and keep their addresses", "[plugins]") {
  const std::size_t builtins = planner_entries().size();
  const PlannerEntry* rrt = find_planner("rrt");
  REQUIRE(rrt != nullptr);
  CHECK(rrt->plugin.empty());
  {
    const PluginRegistrationScope scope("test_plugin@2.0");
    register_planner({"test_planner", "a test", {{"step", 5, 1, 10, "step"}}, make_test_planner});
  }
  REQUIRE(planner_entries().size() == builtins + 1);
  CHECK(planner_names().back() == "test_planner");
  CHECK(find_planner("rrt") == rrt);
  CHECK(find_planner("test_planner")->plugin == "test_plugin@2.0");
  CHECK(make_planner("test_planner", {{"step", 2}}) != nullptr);
  CHECK_THROWS_WITH(make_planner("test_planner", {{"step", 20}}), Catch::Contains("must be in [1, 10]"));
  // Registration outside a scope is a built-in-like entry (no plugin).
  register_planner({"test_planner_2", "another", {{"step", 5, 1, 10, "step"}}, make_test_planner});
  CHECK(find_planner("test_planner_2")->plugin.empty());
}

TEST_CASE("a registration of an existing or malformed name is refused", "[plugins]") {
  const std::size_t before = planner_entries().size();
  CHECK_THROWS_WITH(register_planner({"rrt", "again", {}, make_test_planner}),
                    "planner 'rrt' is already registered (built in)");
  CHECK_THROWS_WITH(register_planner({"", "nameless", {}, make_test_planner}), Catch::Contains("needs a name"));
  CHECK_THROWS_WITH(register_planner({"no_factory", "x", {}, nullptr}), Catch::Contains("has no factory"));
  CHECK_THROWS_WITH(register_planner({"bad_default", "x", {{"step", 50, 1, 10, "step"}}, make_test_planner}),
                    Catch::Contains("default of parameter 'step' must be in [1, 10], got 50"));
  CHECK_THROWS_WITH(
      register_planner({"twice", "x", {{"step", 5, 1, 10, "a"}, {"step", 5, 1, 10, "b"}}, make_test_planner}),
      Catch::Contains("declared twice"));
  CHECK(planner_entries().size() == before);
  {
    const PluginRegistrationScope scope("first@1");
    register_pattern({"test_pattern", "copy of parallel_line", {}, true, find_pattern("parallel_line")->make});
  }
  CHECK_THROWS_WITH(register_pattern({"test_pattern", "again", {}, true, find_pattern("parallel_line")->make}),
                    "pattern 'test_pattern' is already registered by plugin first@1");
  CHECK_THROWS_WITH(register_generator({"forest", "again", {}, find_generator("urban")->generate}),
                    "generator 'forest' is already registered (built in)");
}

TEST_CASE("a plugin's identity enters its trials' seeds and leaves the built-ins' alone", "[plugins]") {
  const auto seeds = [](const std::string& plugin_pattern) {
    const std::string text = R"({"format_version": 1, "name": "s", "seed": 7, "experiments": [{"kind": "coverage",
      "regions": [{"name": "r", "length_m": 300, "breadth_m": 100}], "sweep_width_m": 10, "altitude_m": 25,
      "speed_m_s": 10, "patterns": ["parallel_line", ")" + plugin_pattern + R"("]}]})";
    const Scenario s = parse_scenario(text, "s.json");
    const TrialSpace space(s);
    return std::pair{space.trial(0).seed, space.trial(1).seed};
  };
  {
    const PluginRegistrationScope scope("seeds@1.0");
    register_pattern({"seed_test_a", "parallel_line again", {}, true, find_pattern("parallel_line")->make});
  }
  {
    const PluginRegistrationScope scope("seeds@1.1");
    register_pattern({"seed_test_b", "parallel_line again", {}, true, find_pattern("parallel_line")->make});
  }
  const auto [builtin_a, plugin_a] = seeds("seed_test_a");
  const auto [builtin_b, plugin_b] = seeds("seed_test_b");
  // parallel_line's seed does not depend on the plugin beside it; the
  // plugins' seeds differ (name and version; the install test checks the
  // same name at two versions).
  CHECK(builtin_a == builtin_b);
  CHECK(plugin_a != plugin_b);
  CHECK(plugin_a != builtin_a);
}
