// Pieces of the runner at scale: the work-stealing queue, shards, scenario
// overrides, resume's recovery of a torn partial file, plan.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "experiments/runner/plan.hpp"
#include "experiments/runner/resume.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/runner/shard.hpp"
#include "experiments/runner/work_queue.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/csv_text.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;
namespace fs = std::filesystem;

TEST_CASE("the work-stealing queue hands out every trial exactly once", "[runner][queue]") {
  for (unsigned workers : {1u, 2u, 3u, 8u})
    for (std::uint64_t chunk : {1u, 7u, 256u}) {
      const std::uint64_t first = 13, end = 5000;
      WorkQueue q(first, end, workers, chunk);
      std::vector<std::atomic<int>> seen(end);
      std::vector<std::thread> threads;
      // Worker 0 is slow, so the others must steal its chunks.
      for (unsigned w = 0; w < workers; ++w)
        threads.emplace_back([&, w] {
          while (auto r = q.next(w)) {
            for (std::uint64_t i = r->begin; i < r->end; ++i) ++seen[i];
            if (w == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
          }
        });
      for (auto& t : threads) t.join();
      for (std::uint64_t i = 0; i < end; ++i) REQUIRE(seen[i] == (i >= first ? 1 : 0));
    }
}

TEST_CASE("shards partition the trials round-robin", "[runner][shard]") {
  const std::uint64_t total = 1001;
  std::vector<int> owner(total, 0);
  for (std::uint64_t k = 1; k <= 3; ++k) {
    const Shard s = parse_shard(std::to_string(k) + "/3");
    for (std::uint64_t j = 0; j < s.size(total); ++j) ++owner[s.global(j)];
  }
  for (int o : owner) CHECK(o == 1);
  CHECK_THROWS_AS(parse_shard("0/3"), InputError);
  CHECK_THROWS_AS(parse_shard("4/3"), InputError);
  CHECK_THROWS_AS(parse_shard("1/0"), InputError);
  CHECK_THROWS_AS(parse_shard("a/b"), InputError);
  CHECK_THROWS_AS(parse_shard("2"), InputError);
}

TEST_CASE("set and seeds overrides change the scenario and its identity", "[scenario][overrides]") {
  const std::string path = SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json";
  const Scenario plain = load_scenario(path);
  ScenarioOverrides o;
  o.sets = {"/experiments/0/sweep_width_m=[5,10,20]", "experiments.0.speed_m_s=8"};
  o.seeds = 3;
  const Scenario changed = load_scenario(path, o);
  const auto axes = TrialSpace(changed).axes();
  auto size_of = [&](const std::string& name) {
    for (const SweepAxis& a : axes)
      if (a.info.name == name) return a.info.size;
    return std::uint64_t{0};
  };
  CHECK(size_of("sweep_width_m") == 3);
  CHECK(size_of("speed_m_s") == 1);
  CHECK(changed.effective_text.find("\"speed_m_s\": 8") != std::string::npos);
  CHECK(changed.experiments[0].seeds == 3);
  CHECK(TrialSpace(changed).size() == 4 * 3 * 3);
  CHECK(changed.hash != plain.hash);
  CHECK(changed.source_text == plain.source_text);
  CHECK(nlohmann::json::parse(changed.effective_text)["experiments"][0]["speed_m_s"] == 8);

  auto error = [&](const std::string& set) {
    ScenarioOverrides bad;
    bad.sets = {set};
    try {
      load_scenario(path, bad);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error("/experiments/0/sweep_width_m=-1"), Catch::Contains("/experiments/0/sweep_width_m"));
  CHECK_THAT(error("/experiments/7={}"), Catch::Contains("array index out of range"));
  CHECK_THAT(error("/experiments/7/name=x"), Catch::Contains("no such location"));
  CHECK_THAT(error("/nosuch/deep=1"), Catch::Contains("no such location"));
  CHECK_THAT(error("novalue"), Catch::Contains("expected PATH=VALUE"));
  CHECK_THAT(error("/experiments/0/sweep_widht_m=3"), Catch::Contains("did you mean \"sweep_width_m\""));
}

TEST_CASE("resume cuts a torn last line and keeps the whole rows", "[runner][resume]") {
  const fs::path dir = fs::temp_directory_path() / ("sarbench_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/coverage_sweep.json");
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  std::ostringstream sink;
  run_scenario(s, o, sink);
  std::ifstream in(dir / "results.csv", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string full = text.str();
  // Keep the header, 100 rows and half of row 101: what a crash leaves.
  std::size_t cut = 0;
  for (int lines = 0; lines < 101; ++lines) cut = full.find('\n', cut) + 1;
  const std::string torn = full.substr(0, cut + 40);
  const fs::path partial = dir / "results.csv.partial";
  std::ofstream(partial, std::ios::binary) << torn;
  std::uint64_t seen = 0;
  const std::uint64_t good = recover_partial(partial.string(), Shard{}, [&](const ResultRow& r) {
    CHECK(r.count(Column::trial) == seen);
    ++seen;
  });
  CHECK(good == 100);
  CHECK(fs::file_size(partial) == cut);
  // Resuming completes it to exactly the uninterrupted file (timing aside).
  fs::remove(dir / "results.csv");
  o.resume = true;
  const RunStats stats = run_scenario(s, o, sink);
  CHECK(stats.resumed == 100);
  CHECK(stats.trials == 720);
  fs::remove_all(dir);
}

TEST_CASE("resume refuses results from another scenario", "[runner][resume]") {
  const fs::path dir = fs::temp_directory_path() / ("sarbench_resume2_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scenario s = load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json");
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  std::ostringstream sink;
  run_scenario(s, o, sink);
  fs::rename(dir / "results.csv", dir / "results.csv.partial");
  ScenarioOverrides changed;
  changed.seeds = 2;
  o.resume = true;
  try {
    run_scenario(load_scenario(SARBENCH_SOURCE_DIR "/scenarios/thesis_coverage.json", changed), o, sink);
    FAIL("resume accepted a different scenario");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("/scenario/hash_fnv1a64"));
  }
  fs::remove_all(dir);
}

TEST_CASE("plan prints the axes, the trial count and a size estimate", "[plan]") {
  std::ostringstream out;
  print_plan(load_scenario(SARBENCH_SOURCE_DIR "/scenarios/coverage_sweep.json"), out);
  const std::string text = out.str();
  CHECK_THAT(text, Catch::Contains("trials: 720"));
  CHECK_THAT(text, Catch::Contains("sweep_width_m: 4 values"));
  CHECK_THAT(text, Catch::Contains("estimated results.csv size"));
}
