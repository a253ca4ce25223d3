// The one way tests run the real omokage binary (or a shell command line around it):
// exit status, stdout and stderr captured through private temporary files.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace omokage::testing {

struct CommandResult {
  int status = -1;  ///< exit status, -1 when the program did not exit normally (a crash)
  std::string out;  ///< stdout
  std::string err;  ///< stderr
  /// stdout, then stderr: for what may be said on either.
  std::string all() const { return out + err; }
};

/// `arg` as one shell word.
inline std::string ShellQuoted(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The binary under test, as a shell word.
inline std::string OmokageCommand() { return ShellQuoted(OMOKAGE_BINARY); }

namespace detail {

/// A new empty file of this process's own, for one stream of one command.
inline std::string CaptureFile() {
  std::string path = (std::filesystem::temp_directory_path() / "omokage-run-XXXXXX").string();
  const int fd = ::mkstemp(path.data());
  if (fd >= 0) ::close(fd);
  return path;
}

inline std::string TakeFile(const std::string& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::filesystem::remove(path);
  return bytes;
}

/// `command` with each word OMOKAGE (not OMOKAGE_X or OMOKAGE=) replaced by the binary.
inline std::string WithBinary(std::string command) {
  const std::string word = "OMOKAGE";
  auto is_word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  for (size_t at = command.find(word); at != std::string::npos; at = command.find(word, at)) {
    const size_t end = at + word.size();
    const bool alone =
        (at == 0 || !is_word_char(command[at - 1])) &&
        (end == command.size() || (!is_word_char(command[end]) && command[end] != '='));
    if (!alone) {
      at = end;
      continue;
    }
    command.replace(at, word.size(), OmokageCommand());
    at += OmokageCommand().size();
  }
  return command;
}

/// Runs the shell command line `line` as it is, capturing stdout and stderr.
inline CommandResult RunLine(const std::string& line) {
  const std::string out = CaptureFile(), err = CaptureFile();
  const int raw = std::system(("(" + line + ") >" + out + " 2>" + err).c_str());
  CommandResult result;
  result.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = TakeFile(out);
  result.err = TakeFile(err);
  return result;
}

}  // namespace detail

/// Runs the shell command line `command` as a whole (pipes, variables and redirections
/// inside it stay its own), capturing what it writes to stdout and stderr. The word
/// OMOKAGE in it stands for the binary under test: "OMOKAGE_SIMD=avx2 OMOKAGE frame ...".
inline CommandResult RunShell(const std::string& command) {
  return detail::RunLine(detail::WithBinary(command));
}

/// Runs `omokage ARGS`, `args` being shell words ("render 'a b.yaml' -o out.mp4").
inline CommandResult RunOmokage(const std::string& args) {
  return detail::RunLine(OmokageCommand() + " " + args);
}

/// Runs `omokage` with each of `args` as one argument, whatever it holds.
inline CommandResult RunOmokageArgs(const std::vector<std::string>& args) {
  std::string words;
  for (const auto& arg : args) words += " " + ShellQuoted(arg);
  return detail::RunLine(OmokageCommand() + words);
}

/// A refusal as every command gives it: exit 2, one "omokage: error: " line that says
/// `says`, nothing on stdout.
inline void ExpectOneLineError(const CommandResult& run, const std::string& says) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err.rfind("omokage: error: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(says), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
}

}  // namespace omokage::testing
