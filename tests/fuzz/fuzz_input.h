// Shared by the fuzz harnesses: each input is written to a file in a private folder and
// handed to the same reader the program uses on a user's file, so the file checks are
// fuzzed too. The program's promise for bad input is an InputError (exit 2 with a
// message); anything else escaping a reader (bad_alloc, Failure, a crash) is a finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "util/error.h"

namespace omokage::fuzz {

/// The folder the inputs are written to, made once per process under $TMPDIR.
inline const std::string& WorkFolder() {
  static const std::string folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/omokage-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("omokage fuzz: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  return folder;
}

/// Writes `bytes` to WorkFolder()/name and returns the path.
inline std::string WriteInput(const std::string& name, const std::string& bytes) {
  const std::string path = WorkFolder() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::perror(("omokage fuzz: writing " + path).c_str());
    std::abort();
  }
  return path;
}

/// Runs `read`; an InputError is the expected answer to bad input, any other exception
/// aborts so that libFuzzer keeps the input.
template <typename Read>
void ExpectOnlyInputErrors(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omokage fuzz: not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace omokage::fuzz
