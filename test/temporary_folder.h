// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A test whose files live in a folder of its own (named after the test and the process),
// made before and removed after, with a small clean cube.off in it.
#ifndef FPSMOOTH_TEST_TEMPORARY_FOLDER_H
#define FPSMOOTH_TEST_TEMPORARY_FOLDER_H

#include "demo_cube.h"
#include "mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <unistd.h>

class Temporary_folder_test : public ::testing::Test
{
protected:
  std::filesystem::path dir;

  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = std::filesystem::temp_directory_path() /
          (std::string("fpsmooth_test_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(4), path("cube.off"));
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::string path(const std::string& name) const { return (dir / name).string(); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  static std::string slurp(const std::string& file)
  {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // the number of files in the test folder
  std::size_t file_count() const
  {
    return std::size_t(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
  }
};

#endif
