#include "io/input_file.hpp"

#include <sys/stat.h>

#include "io/input_limits.hpp"

namespace seasweep::io {

std::optional<std::string> input_file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  if (S_ISDIR(st.st_mode)) return "is a directory; expected a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe); expected a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device; expected a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket; expected a regular file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxInputFileBytes) {
    return "is " + std::to_string(st.st_size) + " bytes; input files are limited to " +
           std::to_string(kMaxInputFileBytes >> 20) +
           " MiB (kMaxInputFileBytes, docs/user-guide.md \"Limits\")";
  }
  return std::nullopt;
}

}  // namespace seasweep::io
