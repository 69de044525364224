#include "io/store/store_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"

namespace seasweep::io::detail {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTemporaryInfix = ".creating-";
constexpr int kPublishAttempts = 8;  // retries when another process replaces the file meanwhile

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// Closes a file descriptor on scope exit (and with it any flock taken through it).
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

void fsync_directory(const std::string& path) {
  const fs::path dir = fs::absolute(path).parent_path();
  Descriptor fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() >= 0) (void)::fsync(fd.get());  // best effort: the rename itself has happened
}

// True if nobody else holds a lock on the open file (or the file system has no locks).
bool lock_now(int fd) {
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
  // No lock support (some NFS mounts): HDF5 ignores that too, so do the same.
  return errno != EWOULDBLOCK;
}

// Rename that refuses an existing target (renameat2 RENAME_NOREPLACE; link/unlink where the file
// system lacks it). Returns false with errno EEXIST when the target exists.
bool rename_no_replace(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS) return false;
  if (::link(from.c_str(), to.c_str()) != 0) return false;
  ::unlink(from.c_str());
  return true;
}

}  // namespace

long lock_holder(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  char key[64];
  std::snprintf(key, sizeof(key), "%02x:%02x:%llu", major(st.st_dev), minor(st.st_dev),
                static_cast<unsigned long long>(st.st_ino));
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    // "1: FLOCK  ADVISORY  WRITE 1234 00:2f:5678 0 EOF"; waiters have "->" after the number.
    std::istringstream in(line);
    std::string number, kind, mode, access, pid, id;
    in >> number >> kind;
    if (kind == "->") continue;
    in >> mode >> access >> pid >> id;
    if (id == key) return std::atol(pid.c_str());
  }
  return 0;
}

std::string in_use_message(const std::string& path) {
  const long pid = lock_holder(path);
  return std::string("the store is in use by ") +
         (pid > 0 ? "process " + std::to_string(pid) : "another process") +
         " (it is locked by another process, probably a running sweep or a program reading it); nothing was "
         "changed: "
         "wait for it to finish (or stop it) and retry";
}

std::string temporary_name(const std::string& path) {
  static std::atomic<int> counter{0};
  const fs::path p(path);
  const fs::path name = "." + p.filename().string() + kTemporaryInfix + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++);
  return (p.parent_path() / name).string();
}

void remove_stale_temporaries(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = "." + p.filename().string() + kTemporaryInfix;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !e.is_regular_file(ec)) continue;
    Descriptor fd(::open(e.path().c_str(), O_RDONLY | O_CLOEXEC));
    // A temporary that a live creation holds (HDF5 locks it) is left alone.
    if (fd.get() >= 0 && ::flock(fd.get(), LOCK_EX | LOCK_NB) == 0) fs::remove(e.path(), ec);
  }
}

bool holds_no_store(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) return true;
  if (status.type() != fs::file_type::regular) return false;
  const auto size = fs::file_size(path, ec);
  if (ec) return false;
  if (size == 0) return true;
  if (size >= static_cast<std::uintmax_t>(kMinStoreBytes)) return false;
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {0};
  in.read(signature, sizeof(signature));
  return in && std::memcmp(signature, "\x89HDF\r\n\x1a\n", sizeof(signature)) == 0;
}

void publish(const std::string& temp, const std::string& path, bool replace,
             const std::string& exists_message) {
  for (int attempt = 0; attempt < kPublishAttempts; ++attempt) {
    Descriptor old(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (old.get() < 0) {
      if (errno != ENOENT)
        throw StoreError(path, "", system_error("cannot check whether the existing file is in use"));
      if (rename_no_replace(temp, path)) {
        fsync_directory(path);
        return;
      }
      if (errno != EEXIST) throw StoreError(path, "", system_error("cannot rename the new store into place"));
      continue;  // created meanwhile by another process: look again
    }
    if (!replace) throw StoreError(path, "", exists_message);
    if (!lock_now(old.get())) throw StoreError(path, "", in_use_message(path));
    // The lock is on the file opened above; make sure that is still the one at `path`.
    struct stat held {
    }, now{};
    if (::fstat(old.get(), &held) != 0 || ::stat(path.c_str(), &now) != 0 || held.st_dev != now.st_dev ||
        held.st_ino != now.st_ino) {
      continue;
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
      throw StoreError(path, "", system_error("cannot replace the existing file with the new store"));
    }
    fsync_directory(path);
    return;
  }
  throw StoreError(path, "", "another process keeps replacing the file; nothing was changed: retry");
}

}  // namespace seasweep::io::detail
