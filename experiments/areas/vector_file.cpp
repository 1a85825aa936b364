#include "experiments/areas/vector_file.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "core/backend/optional_module.hpp"

namespace sarbench {

namespace {

using ReadFn = int (*)(const char*, std::vector<VectorFeature>*, std::string*);

}  // namespace

// libsarbench_gis.so (core/backend/optional_module.hpp); SARBENCH_GIS_MODULE overrides.
void* gis_module_symbol(const char* name) {
  static std::once_flag once;
  static void* handle = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    handle = open_optional_module("libsarbench_gis.so", "SARBENCH_GIS_MODULE", "sarbench_gis_read", failure);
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
