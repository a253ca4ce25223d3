// One error convention for the whole program: exceptions, caught at the command line.
//   InputError  bad usage or bad input (exit status 2; nothing written)
//   Failure     something went wrong while running (exit status 1)
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>

namespace omokage {

/// Where in an input file something is: line and column are 1-based, 0 when unknown.
struct FileLoc {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col", "file:line" or "file", whatever is known; empty when nothing is.
  std::string ToString() const;
};
std::ostream& operator<<(std::ostream& os, const FileLoc& loc);

/// Bad input: the message says what is wrong and how to fix it.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what_and_fix);
  InputError(const FileLoc& loc, const std::string& what_and_fix);

  const FileLoc& loc() const { return loc_; }
  /// The message without the location.
  const std::string& detail() const { return detail_; }
  /// Same error, located in `loc` when it had no file yet (used by loaders that call
  /// lower stages which cannot know the file name).
  InputError WithFileIfMissing(const FileLoc& loc) const;

 private:
  FileLoc loc_;
  std::string detail_;
};

/// A failure while running (encoder error, disk full, ...).
class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Something allowed but likely unmeant, on stderr as "omokage: warning: <what>": the
/// run goes on.
void Warn(const std::string& what);

}  // namespace omokage
