// An output file that appears at its destination only when complete: written to a
// temporary file beside the destination, renamed over it at the end.
#pragma once

#include <string>

namespace omokage {

class OutputFile {
 public:
  /// Picks the temporary path "<dir>/.<name>.partial-<pid><ext>" (same folder, so the
  /// rename is atomic; same extension, for writers that choose the format by it).
  explicit OutputFile(std::string destination);
  /// Deletes the temporary file unless Commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& destination() const { return destination_; }
  const std::string& temp_path() const { return temp_path_; }

  /// Renames the temporary file to the destination; Failure when that is impossible.
  void Commit();
  /// Deletes the temporary file now (safe to call from any thread, more than once).
  void Discard();

 private:
  std::string destination_;
  std::string temp_path_;
  bool committed_ = false;
};

/// InputError unless `path`'s folder exists and `path` is not a folder.
void CheckOutputPath(const std::string& path);

}  // namespace omokage
