#include "web_auth.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/sha.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <stdexcept>

namespace radreg::web {
namespace {

constexpr std::size_t kShortestToken = 16;

std::array<std::uint8_t, 32> digest_of(std::string_view token) {
  std::array<std::uint8_t, 32> d{};
  SHA256(reinterpret_cast<const unsigned char*>(token.data()), token.size(), d.data());
  return d;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool starts_with_scheme(std::string_view header, std::string_view scheme) {
  if (header.size() <= scheme.size() || header[scheme.size()] != ' ') return false;
  return std::equal(scheme.begin(), scheme.end(), header.begin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  });
}

// The password of an HTTP Basic credential (base64 of "user:password"); nothing if malformed.
std::optional<std::string> basic_password(std::string_view encoded) {
  encoded = trimmed(encoded);
  if (encoded.empty() || encoded.size() % 4 != 0 || encoded.size() > 4096) return std::nullopt;
  std::string decoded(encoded.size() / 4 * 3, '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(decoded.data()),
                                reinterpret_cast<const unsigned char*>(encoded.data()),
                                static_cast<int>(encoded.size()));
  if (n < 0) return std::nullopt;
  // EVP_DecodeBlock counts the padding's zero bytes too.
  std::size_t size = static_cast<std::size_t>(n);
  if (encoded.back() == '=') --size;
  if (encoded.size() >= 2 && encoded[encoded.size() - 2] == '=') --size;
  decoded.resize(size);
  const auto colon = decoded.find(':');
  if (colon == std::string::npos) return std::nullopt;
  return decoded.substr(colon + 1);
}

}  // namespace

TokenList TokenList::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the tokens file");
  std::vector<std::string> tokens;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string_view token = trimmed(line);
    if (token.empty() || token.front() == '#') continue;
    const auto where = path + ":" + std::to_string(number) + ": ";
    if (std::any_of(token.begin(), token.end(),
                    [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
      throw std::runtime_error(where + "a token has no space inside (one token per line)");
    if (token.size() < kShortestToken)
      throw std::runtime_error(where + "a token of " + std::to_string(token.size()) +
                               " characters is too short (at least " +
                               std::to_string(kShortestToken) + "; e.g. openssl rand -hex 32)");
    tokens.emplace_back(token);
  }
  if (tokens.empty()) throw std::runtime_error(path + ": no token in the tokens file");
  return of(tokens);
}

TokenList TokenList::of(const std::vector<std::string>& tokens) {
  TokenList list;
  for (const auto& t : tokens) list.digests_.push_back(digest_of(t));
  return list;
}

AccessVerdict TokenList::check(std::string_view authorization) const {
  authorization = trimmed(authorization);
  std::string token;
  if (starts_with_scheme(authorization, "Bearer")) {
    token = std::string(trimmed(authorization.substr(7)));
  } else if (starts_with_scheme(authorization, "Basic")) {
    const auto password = basic_password(authorization.substr(6));
    if (!password) return AccessVerdict::bad_credentials;
    token = *password;
  } else {
    return AccessVerdict::no_credentials;
  }
  const auto presented = digest_of(token);
  // Every digest compared, the result gathered without an early exit.
  int matches = 0;
  for (const auto& d : digests_)
    matches |= CRYPTO_memcmp(presented.data(), d.data(), d.size()) == 0 ? 1 : 0;
  return matches != 0 ? AccessVerdict::allowed : AccessVerdict::bad_credentials;
}

}  // namespace radreg::web
