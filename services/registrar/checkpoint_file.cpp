#include "checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "radreg/core/checkpoint.hpp"

namespace radreg::registrar {
namespace {

constexpr std::string_view kMagic = "RADREGCK";
// 2: a target filter holds its information on the sites it touches only.
constexpr std::uint64_t kFileFormat = 2;
constexpr std::size_t kHeader = 8 + 3 * 8;

void put(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }
std::uint64_t get(const std::string& in, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, in.data() + at, 8);
  return v;
}

[[noreturn]] void system_error(const std::string& what, const std::string& path) {
  throw CheckpointFileError(fmt::format("{} {}: {}", what, path, std::strerror(errno)));
}

void write_all(int fd, const std::string& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      system_error("cannot write", path);
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void write_checkpoint_file(const std::string& path, const std::string& payload) {
  std::string bytes(kMagic);
  put(bytes, kFileFormat);
  put(bytes, payload.size());
  put(bytes, core::checkpoint_checksum(payload));
  bytes += payload;
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) system_error("cannot create", tmp);
  try {
    write_all(fd, bytes, tmp);
    if (::fsync(fd) != 0) system_error("cannot sync", tmp);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) system_error("cannot close", tmp);
  if (::rename(tmp.c_str(), path.c_str()) != 0) system_error("cannot rename to", path);
  // The rename itself is durable only once the directory is.
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

std::optional<std::string> read_checkpoint_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) system_error("cannot open", path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeader || std::string_view(bytes).substr(0, kMagic.size()) != kMagic)
    throw CheckpointFileError(fmt::format(
        "{} is not a radreg checkpoint ({} bytes, no '{}' header)", path, bytes.size(), kMagic));
  const std::uint64_t format = get(bytes, 8);
  if (format != kFileFormat)
    throw CheckpointFileError(fmt::format(
        "{} is a checkpoint of format {}; this radreg reads format {}", path, format, kFileFormat));
  const std::uint64_t size = get(bytes, 16);
  if (size != bytes.size() - kHeader)
    throw CheckpointFileError(fmt::format(
        "{} is truncated or padded: its header announces {} bytes of state, the file holds {}",
        path, size, bytes.size() - kHeader));
  std::string payload = bytes.substr(kHeader);
  const std::uint64_t sum = core::checkpoint_checksum(payload);
  if (sum != get(bytes, 24))
    throw CheckpointFileError(fmt::format(
        "{} is damaged: checksum {:016x}, the header says {:016x}", path, sum, get(bytes, 24)));
  return payload;
}

std::string move_checkpoint_aside(const std::string& path) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::string aside = fmt::format("{}.refused-{}", path, stamp);
  for (int i = 1; std::filesystem::exists(aside); ++i)
    aside = fmt::format("{}.refused-{}-{}", path, stamp, i);
  if (::rename(path.c_str(), aside.c_str()) != 0) system_error("cannot move aside", path);
  return aside;
}

bool restore_checkpoint_file(const std::string& path, double period_s,
                             const std::function<void(core::CheckpointReader&)>& restore,
                             const std::function<void()>& clean) {
  std::string why;
  try {
    const std::optional<std::string> payload = read_checkpoint_file(path);
    if (!payload) {
      spdlog::info("checkpoint {}: none yet; starting clean, writing one every {} s", path,
                   period_s);
      return false;
    }
    core::CheckpointReader r(*payload);
    restore(r);
    if (!r.at_end()) r.fail("bytes after the end of the state");
    return true;
  } catch (const CheckpointFileError& e) {
    why = e.what();
  } catch (const core::CheckpointError& e) {
    why = fmt::format("{} cannot be restored: {}", path, e.what());
  }
  clean();
  try {
    const std::string aside = move_checkpoint_aside(path);
    spdlog::error("checkpoint refused: {}. Moved aside to {}; starting clean", why, aside);
  } catch (const CheckpointFileError& e) {
    spdlog::error("checkpoint refused: {}. Starting clean; and it could not be moved aside: {}",
                  why, e.what());
  }
  return false;
}

}  // namespace radreg::registrar
