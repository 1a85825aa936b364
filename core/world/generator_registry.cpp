#include "core/world/generator_registry.hpp"

#include "core/params/named_entries.hpp"
#include <stdexcept>

#include "core/params/registration.hpp"

namespace sarbench {

Registry<GeneratorEntry>& generator_registry() {
  static Registry<GeneratorEntry> registry("generator");
  return registry;
}

const std::deque<GeneratorEntry>& generator_entries() { return generator_registry().entries(); }

const GeneratorEntry* find_generator(const std::string& name) { return find_named(generator_entries(), name); }

std::vector<std::string> generator_names() { return names_of(generator_entries()); }

void register_generator(GeneratorEntry entry) {
  const bool has_factory = entry.generate != nullptr;
  append_registration(generator_registry().entries_for_append(), std::move(entry), "generator", has_factory);
}

}  // namespace sarbench
