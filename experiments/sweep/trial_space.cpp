#include "experiments/sweep/trial_space.hpp"

#include <limits>
#include <stdexcept>

namespace sarbench {

namespace {
std::uint64_t checked_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    throw std::overflow_error("trial count overflows 64 bits");
  return a * b;
}
}  // namespace

TrialSpace::TrialSpace(const Scenario& scenario) {
  for (const ExperimentSpec& e : scenario.experiments) {
    Block b{&e, total_, 1, {}};
    for (const SweepAxisInfo& a : e.spec->axes()) b.radix.push_back(a.size);
    b.radix.push_back(e.seeds);
    for (std::uint64_t r : b.radix) b.count = checked_mul(b.count, r);
    if (total_ > std::numeric_limits<std::uint64_t>::max() - b.count)
      throw std::overflow_error("trial count overflows 64 bits");
    total_ += b.count;
    blocks_.push_back(std::move(b));
  }
}

std::vector<SweepAxis> TrialSpace::axes() const {
  std::vector<SweepAxis> out;
  for (const Block& b : blocks_) {
    for (const SweepAxisInfo& a : b.experiment->spec->axes()) out.push_back({b.experiment->name, a});
    out.push_back({b.experiment->name, {"seeds", b.experiment->seeds, true}});
  }
  return out;
}

Trial TrialSpace::trial(std::uint64_t index) const {
  if (index >= total_) throw std::out_of_range("trial index out of range");
  std::size_t bi = 0;
  while (index >= blocks_[bi].first + blocks_[bi].count) ++bi;
  const Block& b = blocks_[bi];
  // Decode mixed radix, innermost (last) digit first.
  std::vector<std::uint64_t> digit(b.radix.size());
  std::uint64_t rest = index - b.first;
  for (std::size_t k = b.radix.size(); k-- > 0;) {
    digit[k] = rest % b.radix[k];
    rest /= b.radix[k];
  }
  Trial t;
  t.index = index;
  t.experiment = b.experiment;
  t.seed_index = digit.back();
  digit.pop_back();
  b.experiment->spec->decode(digit, t);
  return t;
}

}  // namespace sarbench
