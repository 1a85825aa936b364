#pragma once
// `sarbench planners`, `patterns`, `generators`, `objectives`: what is
// registered (built in or from plugins) with the declared parameters; and the
// installed data directory (`sarbench --data-dir`).
#include <ostream>
#include <string>

namespace sarbench {

void list_planners(std::ostream& out);
void list_patterns(std::ostream& out);
void list_generators(std::ostream& out);
// The best-direction objectives (`best_angle_objective`), in name order.
void list_objectives(std::ostream& out);
// Loaded plugins: path, name, version, SHA-256 (nothing when none).
void list_plugins(std::ostream& out);

// share/sarbench next to the executable (<prefix>/bin/../share/sarbench)
// when it exists, else the source tree's folder this binary was built
// from; empty when neither exists.
std::string data_dir();

}  // namespace sarbench
