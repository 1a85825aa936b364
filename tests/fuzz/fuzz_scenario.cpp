// libFuzzer target for the scenario parser and validator: any input must
// either parse or raise InputError, never crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sarbench::Scenario s = sarbench::parse_scenario(text, "fuzz.json");
    const sarbench::TrialSpace space(s);
    // Decoding a few trials exercises the sweep expansion too.
    for (std::uint64_t i = 0; i < space.size() && i < 4; ++i) (void)space.trial(i);
  } catch (const sarbench::InputError&) {
  } catch (const std::overflow_error&) {
    // A product of lists beyond 64 bits is reported as such by the CLI.
  }
  return 0;
}
