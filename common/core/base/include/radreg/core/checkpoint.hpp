#pragma once
// The bytes of a registrar checkpoint: a flat little-endian record the engine writes field by
// field and reads back with every length checked. Reading never trusts the input: a size
// beyond what is left, a count beyond a sane limit or a value of the wrong kind throws
// CheckpointError saying where and what, and nothing is left half-restored (the caller
// discards the Registrar it was reading into).
//
// The record carries no pointers: objects several owners share (an aligned unit that the
// next one is whitened on) are written once per target and referred to by index.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace radreg::core {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void boolean(bool v) { u64(v ? 1 : 0); }
  void text(std::string_view s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  template <class Derived>
  void matrix(const Eigen::MatrixBase<Derived>& m) {
    u64(static_cast<std::uint64_t>(m.rows()));
    u64(static_cast<std::uint64_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) f64(m(r, c));
  }
  void optional_i64(const std::optional<std::int64_t>& v) {
    boolean(v.has_value());
    if (v) i64(*v);
  }
  // A section marker: a reader that lost its place fails here, naming the section.
  void tag(std::string_view name) { text(name); }

  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(std::string_view bytes) : bytes_(bytes) {}

  std::uint64_t u64(const char* what) { return pod<std::uint64_t>(what); }
  std::int64_t i64(const char* what) { return pod<std::int64_t>(what); }
  double f64(const char* what) { return pod<double>(what); }
  bool boolean(const char* what);
  std::string text(const char* what);
  // A count of things each at least `min_bytes` long: more than the bytes left is corrupt.
  std::size_t count(const char* what, std::size_t min_bytes = 8);
  // An index into a table of `size` entries, or -1.
  int index(const char* what, std::size_t size, bool allow_none);
  template <class M>
  void matrix(const char* what, M& m);
  std::optional<std::int64_t> optional_i64(const char* what) {
    if (!boolean(what)) return std::nullopt;
    return i64(what);
  }
  void tag(std::string_view name);
  bool at_end() const { return pos_ == bytes_.size(); }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& why) const;

 private:
  template <class T>
  T pod(const char* what) {
    if (bytes_.size() - pos_ < sizeof(T)) fail(std::string("truncated reading ") + what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

template <class M>
void CheckpointReader::matrix(const char* what, M& m) {
  const std::uint64_t rows = u64(what);
  const std::uint64_t cols = u64(what);
  if (rows != 0 && cols > (bytes_.size() - pos_) / 8 / rows)
    fail(std::string(what) + ": a matrix larger than the checkpoint");
  constexpr int kRows = M::RowsAtCompileTime;
  constexpr int kCols = M::ColsAtCompileTime;
  if ((kRows != Eigen::Dynamic && rows != static_cast<std::uint64_t>(kRows)) ||
      (kCols != Eigen::Dynamic && cols != static_cast<std::uint64_t>(kCols)))
    fail(std::string(what) + ": a matrix of the wrong shape");
  m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = f64(what);
}

// FNV-1a, 64 bits: detects a torn or altered checkpoint file (not an attacker).
std::uint64_t checkpoint_checksum(std::string_view bytes);

}  // namespace radreg::core
