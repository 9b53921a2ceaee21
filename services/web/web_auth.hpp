#pragma once
// Who may read radreg-web (web.auth.tokens_file): a request carries one of the file's tokens as
// `Authorization: Bearer TOKEN`, or as the password of HTTP Basic (any user name), so that a
// browser's own login prompt and Prometheus's basic_auth work without a login page of ours.
// Tokens are kept as SHA-256 digests and every one is compared in constant time, so neither the
// answer's timing nor a core dump gives a token away.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace radreg::web {

enum class AccessVerdict {
  allowed,
  no_credentials,   // no Authorization header, or one of another scheme: 401
  bad_credentials,  // a token that is not in the file: 403
};

class TokenList {
 public:
  // Reads one token per line (blank lines and lines starting with '#' skipped, spaces around a
  // token trimmed). Throws std::runtime_error naming the file and line: unreadable, no token,
  // a token shorter than 16 characters or with a space inside.
  static TokenList load(const std::string& path);
  static TokenList of(const std::vector<std::string>& tokens);  // for tests
  // The verdict on a request's Authorization header (empty: none).
  AccessVerdict check(std::string_view authorization) const;
  std::size_t size() const { return digests_.size(); }

 private:
  std::vector<std::array<std::uint8_t, 32>> digests_;
};

}  // namespace radreg::web
