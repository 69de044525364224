#pragma once
// An output file (report, drawing, export), written beside its target and renamed into place on
// commit(), so that a failed or interrupted command never leaves half a file.
#include <fstream>
#include <string>

namespace seasweep::io {

class AtomicFile {
 public:
  // Opens "<path>.tmp-<pid>" for writing; throws OutputError naming the path if it cannot.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&&) noexcept = default;
  AtomicFile& operator=(AtomicFile&&) noexcept = default;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes and closes the temporary file and renames it onto the target; throws
  // OutputError naming the path (a full disk, a read-only directory) and removes it.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace seasweep::io
