#pragma once
// SHA-256 (FIPS 180-4), for the plugin identities in manifests.
#include <string>
#include <string_view>

namespace sarbench {

// Lower-case hex digest of `data`.
std::string sha256_hex(std::string_view data);
// Lower-case hex digest of a file's bytes; throws std::runtime_error when it
// cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace sarbench
