// An InputError's place and words, checked the same way for every reader: the file,
// line and column it names, words its message must hold, and one line only.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "util/error.h"

namespace omokage::testing {

inline void ExpectLocated(const InputError& e, const std::string& file, int line, int column,
                          const std::string& words) {
  EXPECT_EQ(e.loc().file, file) << e.what();
  EXPECT_EQ(e.loc().line, line) << e.what();
  EXPECT_EQ(e.loc().column, column) << e.what();
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
}

}  // namespace omokage::testing
