#include "core/backend/optional_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace sarbench {

void* open_optional_module(const std::string& file, const char* override_env, const char* required_symbol,
                           std::string& failure) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv(override_env)) candidates.push_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back((exe.parent_path() / file).string());
    candidates.push_back((exe.parent_path().parent_path() / "lib" / file).string());
  }
  Dl_info self{};
  if (::dladdr(reinterpret_cast<const void*>(&open_optional_module), &self) != 0 && self.dli_fname != nullptr)
    candidates.push_back((std::filesystem::path(self.dli_fname).parent_path() / file).string());
  candidates.push_back(file);  // the loader's search path
  for (const std::string& c : candidates) {
    void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      failure = ::dlerror();
      continue;
    }
    if (::dlsym(h, required_symbol)) return h;
    failure = c + " has no " + required_symbol;
  }
  return nullptr;
}

}  // namespace sarbench
