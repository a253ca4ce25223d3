// The files of a PNG sequence, appearing in their folder only once all are written: they
// are written into a hidden temporary folder and moved into place at the end, so an
// error or a signal leaves the destination as it was.
#pragma once

#include <string>
#include <vector>

namespace omokage {

class OutputFolder {
 public:
  /// `folder` is the destination: an existing folder (the temporary one is made inside
  /// it, so that the moves stay on its file system), or a name whose parent folder
  /// exists (the temporary one is made beside it and renamed to it at the end).
  /// Temporary folders of runs that were killed (SIGKILL) are removed first.
  explicit OutputFolder(std::string folder);
  /// Removes the temporary folder and its files unless Commit() succeeded.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where to write the file that is to be `name` in the destination.
  std::string TempPath(const std::string& name) const;

  /// Moves the files `names` (all written to TempPath) into the destination, replacing
  /// files of the same names and leaving other files there alone. InputError when one
  /// of them would replace a file this run read (nothing is moved then), Failure when
  /// the disk refuses.
  void Commit(const std::vector<std::string>& names);

 private:
  void Discard();

  std::string destination_;
  std::string temp_;
  bool destination_existed_;
  bool committed_ = false;
};

/// InputError unless `folder` is an existing folder or absent with an existing parent;
/// an existing file of another kind is refused.
void CheckOutputFolder(const std::string& folder);

}  // namespace omokage
