// An output file that appears at its destination only when complete: written to a
// temporary file beside the destination, renamed over it at the end.
#pragma once

#include <string>

namespace omokage {

class OutputFile {
 public:
  /// Creates the temporary file "<dir>/.<name>.partial-<pid>-<random><ext>" (same folder,
  /// so the rename is atomic; same extension, for writers that choose the format by it;
  /// see util/temp_file.h). A
  /// symbolic link's target is the destination; a device or pipe (/dev/null, a FIFO)
  /// gets the finished file copied into it, from a temporary file in the temp folder.
  explicit OutputFile(std::string destination);
  /// Deletes the temporary file unless Commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& destination() const { return destination_; }
  const std::string& temp_path() const { return temp_path_; }

  /// Renames the temporary file to the destination (or copies it into a device or pipe);
  /// InputError when the destination is one of the run's inputs, Failure when the
  /// disk refuses.
  void Commit();
  /// Deletes the temporary file now (safe to call from any thread, more than once).
  void Discard();

 private:
  bool into_special_;
  std::string destination_;
  std::string temp_path_;
  bool committed_ = false;
};

/// InputError unless `path`'s folder exists and `path` is not a folder.
void CheckOutputPath(const std::string& path);

}  // namespace omokage
