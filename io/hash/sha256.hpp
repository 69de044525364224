#pragma once
// SHA-256 (FIPS 180-4) for the config and hull-file hashes that resume and merge compare.
#include <string>
#include <string_view>

namespace seasweep::io {

// Lower-case hex digest of `data`.
std::string sha256_hex(std::string_view data);

// Digest of a file's bytes; a file that cannot be read is a ConfigError naming it.
std::string sha256_file(const std::string& path);

}  // namespace seasweep::io
