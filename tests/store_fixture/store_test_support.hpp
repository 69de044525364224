#pragma once
// Temporary directories and small file-system mounts for the store tests.
#include <sys/mount.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>

namespace seasweep::testing {

// A unique directory under the system temp dir, removed (with its contents) on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ =
        std::filesystem::temp_directory_path() / ("seasweep-store-" + std::to_string(::getpid()) + "-" +
                                                  std::to_string(stamp) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// A tmpfs mounted on a fresh directory (needs root, or CAP_SYS_ADMIN). `error()` says why a
// mount failed; the tests that need one fail with it rather than skip.
class TmpfsMount {
 public:
  explicit TmpfsMount(const std::string& options, unsigned long flags = 0) {
    std::filesystem::create_directories(dir_.path() / "mnt");
    mountpoint_ = (dir_.path() / "mnt").string();
    if (::mount("tmpfs", mountpoint_.c_str(), "tmpfs", flags, options.c_str()) != 0) {
      error_ = "mount -t tmpfs -o " + options + " tmpfs " + mountpoint_ + " failed: " + std::strerror(errno) +
               " (the test needs root or CAP_SYS_ADMIN)";
    } else {
      mounted_ = true;
    }
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  ~TmpfsMount() {
    if (mounted_) ::umount2(mountpoint_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  std::string file(const std::string& name) const { return mountpoint_ + "/" + name; }
  const std::string& path() const { return mountpoint_; }

 private:
  TempDir dir_;
  std::string mountpoint_;
  bool mounted_ = false;
  std::string error_;
};

}  // namespace seasweep::testing
