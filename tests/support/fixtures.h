// Test fixtures shared by the GPU and CLI tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "gpu/context.h"

namespace pbrcheck::test {

// One OpenGL context for every test of the suite (llvmpipe where there is no GPU).
class GpuSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = gpu::Context::create(); }
  static void TearDownTestSuite() { context_.reset(); }
  static gpu::Context& context() { return *context_; }

 private:
  static inline std::unique_ptr<gpu::Context> context_;
};

// A fresh folder per test, unique to this process so that `ctest -j` runs share nothing.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pbrcheck_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

}  // namespace pbrcheck::test
