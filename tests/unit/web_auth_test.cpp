// radreg-web's tokens (web_auth.hpp): Bearer and HTTP Basic (the token as password, any user)
// are let in with a token of the file and no other; no header, or another scheme, is "no
// credentials" (401, so a browser asks); a bad tokens file is refused naming file and line.

#include <gtest/gtest.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "web_auth.hpp"

namespace radreg::web {
namespace {

const std::string kToken = "0123456789abcdef0123456789abcdef";
const std::string kOther = "fedcba9876543210fedcba9876543210";

std::string basic(const std::string& user_and_password) {
  std::string out(4 * ((user_and_password.size() + 2) / 3), '\0');
  EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                  reinterpret_cast<const unsigned char*>(user_and_password.data()),
                  static_cast<int>(user_and_password.size()));
  return "Basic " + out;
}

TEST(WebAuth, BearerAndBasicWithATokenOfTheFile) {
  const TokenList tokens = TokenList::of({kToken, kOther});
  EXPECT_EQ(tokens.check("Bearer " + kToken), AccessVerdict::allowed);
  EXPECT_EQ(tokens.check("bearer " + kOther), AccessVerdict::allowed) << "the scheme's case";
  EXPECT_EQ(tokens.check(basic("prometheus:" + kToken)), AccessVerdict::allowed);
  EXPECT_EQ(tokens.check(basic(":" + kOther)), AccessVerdict::allowed) << "no user name";
  EXPECT_EQ(tokens.check("Bearer " + kToken + "x"), AccessVerdict::bad_credentials);
  EXPECT_EQ(tokens.check("Bearer " + kToken.substr(1)), AccessVerdict::bad_credentials);
  EXPECT_EQ(tokens.check("Bearer "), AccessVerdict::no_credentials) << "a scheme, no token";
  EXPECT_EQ(tokens.check(basic(kToken)), AccessVerdict::bad_credentials) << "no colon: no password";
  EXPECT_EQ(tokens.check(basic("user:wrong-token-wrong-token")), AccessVerdict::bad_credentials);
  EXPECT_EQ(tokens.check("Basic %%%%"), AccessVerdict::bad_credentials) << "not base64";
  EXPECT_EQ(tokens.check(""), AccessVerdict::no_credentials);
  EXPECT_EQ(tokens.check("Digest username=x"), AccessVerdict::no_credentials);
  EXPECT_EQ(tokens.check(kToken), AccessVerdict::no_credentials) << "a token without a scheme";
}

class TokensFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("radreg-tokens-" + std::to_string(::getpid()) + ".txt"))
                          .string();
};

TEST_F(TokensFile, CommentsAndBlankLinesSkipped) {
  const TokenList t =
      TokenList::load(write("# the C2 room\n\n  " + kToken + "  \n" + kOther + "\n"));
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.check("Bearer " + kToken), AccessVerdict::allowed);
}

TEST_F(TokensFile, BadFilesNameFileAndLine) {
  const auto refused = [&](const std::string& text, const std::string& what) {
    try {
      TokenList::load(write(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused("# nothing\n\n", path_ + ": no token");
  refused(kToken + "\nshort\n", path_ + ":2: a token of 5 characters is too short");
  refused("two tokens-on-one-line\n", path_ + ":1: a token has no space inside");
  EXPECT_THROW(TokenList::load(path_ + ".missing"), std::runtime_error);
}

}  // namespace
}  // namespace radreg::web
