#include "hexforge/storage/file_error.hpp"

#include <gtest/gtest.h>

namespace hexforge::storage {
namespace {

TEST(FileError, WhatNamesFileLineAndProblem) {
  const FileError e("model.mesh", 17, "Hexahedra record 3: vertex index 99 out of range 1..14");
  EXPECT_STREQ(e.what(), "model.mesh:17: Hexahedra record 3: vertex index 99 out of range 1..14");
  EXPECT_EQ(e.file(), "model.mesh");
  EXPECT_EQ(e.line(), 17u);
  EXPECT_EQ(e.problem(), "Hexahedra record 3: vertex index 99 out of range 1..14");
}

TEST(FileError, LineZeroMeansTheWholeFile) {
  const FileError e("dir/model.mesh", 0, "no Hexahedra section");
  EXPECT_STREQ(e.what(), "dir/model.mesh: no Hexahedra section");
}

}  // namespace
}  // namespace hexforge::storage
