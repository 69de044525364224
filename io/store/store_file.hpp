#pragma once
// Placing a store file on disk (docs/store-schema.md "Creation and locking"): a new store is built
// under a temporary name beside its final path and renamed into place once complete, so a kill
// during creation never leaves a half-made store under the real name; an existing store is
// replaced only while this process holds its lock, so a store another process has open (HDF5
// locks every file it opens, with flock(2)) is never destroyed.
#include <string>

namespace seasweep::io::detail {

// A file this short holds at most an HDF5 superblock and a few objects: no store that creation
// finished is this small (tests/unit/store/store_file_test.cpp checks the smallest one).
inline constexpr long long kMinStoreBytes = 4096;

// The process holding a lock on `path`, from /proc/locks; 0 when unknown (another host, no /proc).
long lock_holder(const std::string& path);
// "the store is in use by process N (...); wait for it to finish (or stop it) and retry".
std::string in_use_message(const std::string& path);

// A unique temporary name in the directory of `path`: ".<name>.creating-<pid>-<n>".
std::string temporary_name(const std::string& path);
// Removes temporaries of `path` that no process holds (left by a creation that was killed).
void remove_stale_temporaries(const std::string& path);

// True if `path` is missing, empty, or an HDF5 file shorter than kMinStoreBytes: the stub of a
// creation that was killed before it finished (by a version that created in place), which holds
// no committed condition. A resume starts a new store there.
bool holds_no_store(const std::string& path);

// Renames `temp` to `path` and fsyncs the directory. Where `path` exists: without `replace` a
// StoreError(path, exists_message); with it, the old file is replaced only while this process
// holds an exclusive lock on it, and a file another process holds gives in_use_message().
void publish(const std::string& temp, const std::string& path, bool replace,
             const std::string& exists_message);

}  // namespace seasweep::io::detail
