#include "radreg/core/checkpoint.hpp"

#include <string>

namespace radreg::core {

void CheckpointReader::fail(const std::string& why) const {
  throw CheckpointError(why + " (at byte " + std::to_string(pos_) + " of " +
                        std::to_string(bytes_.size()) + ")");
}

bool CheckpointReader::boolean(const char* what) {
  const std::uint64_t v = u64(what);
  if (v > 1) fail(std::string(what) + ": " + std::to_string(v) + " where a flag (0 or 1) belongs");
  return v == 1;
}

std::size_t CheckpointReader::count(const char* what, std::size_t min_bytes) {
  const std::uint64_t n = u64(what);
  const std::size_t left = bytes_.size() - pos_;
  if (min_bytes > 0 && n > left / min_bytes)
    fail(std::string(what) + ": a count of " + std::to_string(n) + " that the " +
         std::to_string(left) + " bytes left cannot hold");
  return static_cast<std::size_t>(n);
}

std::string CheckpointReader::text(const char* what) {
  const std::size_t n = count(what, 1);
  std::string s(bytes_.substr(pos_, n));
  pos_ += n;
  return s;
}

int CheckpointReader::index(const char* what, std::size_t size, bool allow_none) {
  const std::int64_t i = i64(what);
  if ((i == -1 && allow_none) || (i >= 0 && static_cast<std::uint64_t>(i) < size))
    return static_cast<int>(i);
  fail(std::string(what) + ": index " + std::to_string(i) + " outside the " + std::to_string(size) +
       " entries");
}

void CheckpointReader::tag(std::string_view name) {
  const std::size_t start = pos_;
  const std::uint64_t n = u64("a section tag");
  if (n != name.size() || bytes_.size() - pos_ < n || bytes_.substr(pos_, n) != name) {
    pos_ = start;
    fail("section '" + std::string(name) + "' expected");
  }
  pos_ += n;
}

std::uint64_t checkpoint_checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace radreg::core
