// The registrar's checkpoint file: what is written is read back; anything else (not a
// checkpoint, another format, cut short, altered) is refused with a reason that names the
// file, and a refused file can be moved aside.

#include "checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace radreg::registrar {
namespace {

namespace fs = std::filesystem;

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("radreg-checkpoint-file-" +
            std::to_string(::testing::UnitTest::GetInstance()->current_test_info()->line()) + "-" +
            std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
    path_ = (dir_ / "registrar.checkpoint").string();
    payload_ = std::string("state\0with\0zeros", 16) + std::string(1000, 'x');
    write_checkpoint_file(path_, payload_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void overwrite(const std::string& b) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << b;
  }
  std::string refusal() const {
    try {
      read_checkpoint_file(path_);
    } catch (const CheckpointFileError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
  std::string path_;
  std::string payload_;
};

TEST_F(CheckpointFile, WhatIsWrittenIsReadBack) {
  EXPECT_EQ(read_checkpoint_file(path_), payload_);
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));  // renamed into place
  write_checkpoint_file(path_, "second");
  EXPECT_EQ(read_checkpoint_file(path_), "second");
}

TEST_F(CheckpointFile, NoFileIsNoCheckpoint) {
  EXPECT_EQ(read_checkpoint_file((dir_ / "none").string()), std::nullopt);
}

TEST_F(CheckpointFile, AnotherFileIsNotACheckpoint) {
  overwrite("version: 1\nregistrar: {}\n");
  EXPECT_NE(refusal().find("is not a radreg checkpoint"), std::string::npos) << refusal();
  EXPECT_NE(refusal().find(path_), std::string::npos);
  overwrite("");
  EXPECT_NE(refusal().find("is not a radreg checkpoint"), std::string::npos) << refusal();
}

TEST_F(CheckpointFile, AnotherFormatIsNamed) {
  std::string b = bytes();
  b[8] = 7;  // the format number follows the magic
  overwrite(b);
  EXPECT_NE(refusal().find("format 7"), std::string::npos) << refusal();
}

TEST_F(CheckpointFile, ACheckpointCutShortIsRefused) {
  const std::string b = bytes();
  for (std::size_t n :
       {std::size_t{0}, std::size_t{8}, std::size_t{40}, b.size() / 2, b.size() - 1}) {
    overwrite(b.substr(0, n));
    EXPECT_NE(refusal(), "") << n << " bytes";
  }
  overwrite(b.substr(0, b.size() - 1));
  EXPECT_NE(refusal().find("truncated"), std::string::npos) << refusal();
}

TEST_F(CheckpointFile, AnAlteredByteIsRefused) {
  const std::string b = bytes();
  for (std::size_t at = 32; at < b.size(); at += 97) {
    std::string d = b;
    d[at] = static_cast<char>(d[at] ^ 0x10);
    overwrite(d);
    EXPECT_NE(refusal().find("damaged"), std::string::npos) << "byte " << at;
  }
}

TEST_F(CheckpointFile, ARefusedOneIsMovedAside) {
  overwrite("garbage");
  const std::string aside = move_checkpoint_aside(path_);
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_TRUE(fs::exists(aside));
  EXPECT_EQ(aside.rfind(path_ + ".refused-", 0), 0u) << aside;
  overwrite("garbage again");
  EXPECT_NE(move_checkpoint_aside(path_), aside);  // the earlier one is kept
}

TEST_F(CheckpointFile, AnUnwritableDirectoryIsAnErrorNamingTheFile) {
  const std::string nowhere = (dir_ / "missing" / "cp").string();
  try {
    write_checkpoint_file(nowhere, "x");
    FAIL() << "written into a missing directory";
  } catch (const CheckpointFileError& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radreg::registrar
