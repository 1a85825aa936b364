#include "experiments/areas/vector_file.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace sarbench {

namespace {

using ReadFn = int (*)(const char*, std::vector<VectorFeature>*, std::string*);

}  // namespace

// libsarbench_gis.so beside the executable (build tree) or in ../lib
// (installed); SARBENCH_GIS_MODULE overrides.
void* gis_module_symbol(const char* name) {
  static std::once_flag once;
  static void* handle = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("SARBENCH_GIS_MODULE")) candidates.push_back(env);
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      candidates.push_back((exe.parent_path() / "libsarbench_gis.so").string());
      candidates.push_back((exe.parent_path().parent_path() / "lib" / "libsarbench_gis.so").string());
    }
    candidates.push_back("libsarbench_gis.so");  // the loader's search path
    for (const std::string& c : candidates) {
      void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!h) {
        failure = ::dlerror();
        continue;
      }
      if (::dlsym(h, "sarbench_gis_read")) {
        handle = h;
        return;
      }
      failure = c + " has no sarbench_gis_read";
    }
  });
  if (!handle) throw std::runtime_error("cannot load the GIS reader (libsarbench_gis.so): " + failure);
  void* sym = ::dlsym(handle, name);
  if (!sym) throw std::runtime_error(std::string("the GIS module (libsarbench_gis.so) has no ") + name);
  return sym;
}

namespace {
ReadFn gis_reader() { return reinterpret_cast<ReadFn>(gis_module_symbol("sarbench_gis_read")); }
}  // namespace

std::vector<VectorFeature> read_vector_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  std::vector<VectorFeature> out;
  std::string error;
  if (gis_reader()(path.c_str(), &out, &error) != 0) throw std::runtime_error(error);
  return out;
}

}  // namespace sarbench
