#pragma once
// Sweep axes declared once per kind: the name and size `plan` shows, how a
// value is applied to a trial, and whether it enters the seed. Decoding
// applies the axes in order; the axes' `info` is what `plan` lists.
#include <functional>
#include <vector>

#include "experiments/kinds/experiment_kind.hpp"
#include "experiments/scenario/param_axes.hpp"

namespace sarbench {

template <class Recipe>
struct Axis {
  SweepAxisInfo info;
  std::function<void(std::uint64_t index, Recipe& recipe, Trial& trial)> apply;
};

template <class Recipe>
std::vector<SweepAxisInfo> axis_infos(const std::vector<Axis<Recipe>>& axes) {
  std::vector<SweepAxisInfo> out;
  for (const Axis<Recipe>& a : axes) out.push_back(a.info);
  return out;
}

template <class Recipe>
void apply_axes(const std::vector<Axis<Recipe>>& axes, const std::vector<std::uint64_t>& digits, Recipe& recipe,
                Trial& trial) {
  for (std::size_t i = 0; i < axes.size(); ++i) axes[i].apply(digits[i], recipe, trial);
}

// A list of numbers as an axis that sets one field of the recipe.
template <class Recipe>
Axis<Recipe> number_axis(const std::string& name, const std::vector<double>& values, double Recipe::*field) {
  return {{name, values.size(), true}, [&values, field](std::uint64_t i, Recipe& r, Trial&) { r.*field = values[i]; }};
}

// The vehicle's axes, shared by every kind: presets x corner models, then
// each swept profile override. Both label the trial's params.
template <class Recipe>
void add_vehicle_axes(std::vector<Axis<Recipe>>& axes, const VehicleSpec& v) {
  axes.push_back({{"vehicle.profile x corner_model", v.bases.size(), true}, [&v](std::uint64_t i, Recipe&, Trial& t) {
                    t.profile = v.bases[i];
                    t.add_label(v.labels[i]);
                  }});
  for (const ProfileOverride& o : v.overrides)
    axes.push_back({{"vehicle." + std::string(o.parameter->name), o.values.size(), true},
                    [&o](std::uint64_t i, Recipe&, Trial& t) {
                      t.profile.*(o.parameter->field) = o.values[i];
                      t.add_param(std::string(o.parameter->name), o.values[i]);
                    }});
}

}  // namespace sarbench
