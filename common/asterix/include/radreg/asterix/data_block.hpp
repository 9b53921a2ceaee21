#pragma once
// ASTERIX framing (EUROCONTROL ASTERIX Part 1): a datagram holds data blocks (CAT, LEN, records);
// a record is an FSPEC, one bit per field reference number (FRN) of the category's user
// application profile (UAP) with an FX bit closing each octet, followed by the items present in
// FRN order. Every item's length follows from its rule (fixed, extended, repetitive, compound,
// explicit), so a record can be walked without interpreting its items.
//
// Nothing here trusts the input: every length is checked against what is left, a malformed
// record ends its block (its end is unknown) and is counted by reason, and the next block of
// the datagram is read if its own length was sound.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

namespace radreg::asterix {

using Bytes = std::span<const std::uint8_t>;

enum class DecodeError : std::size_t {
  short_block,                   // fewer than the 3 octets of CAT and LEN
  block_length_beyond_datagram,  // LEN says more than the datagram holds
  block_length_too_small,        // LEN below 3
  unknown_category,              // a category this decoder has no UAP for (block skipped)
  fspec_past_end,                // the FSPEC's FX chain runs past the block
  item_past_end,                 // an item's length runs past the block
  item_beyond_uap,               // an FSPEC bit set for an FRN the UAP does not define
  undefined_subfield,            // a compound item's bit set for a subfield it does not define
  bad_explicit_length,           // an explicit (SP, RE) item whose length octet is 0
  count_
};
inline constexpr std::size_t kDecodeErrorCount = static_cast<std::size_t>(DecodeError::count_);
std::string_view to_string(DecodeError e);

// How long an item is, from its first octets.
struct ItemRule {
  enum class Kind { none, fixed, extended, repetitive, compound, explicit_length };
  Kind kind = Kind::none;  // none: an FRN the UAP leaves unused (spare)
  std::size_t size = 0;    // fixed: the length; extended: each part; repetitive: each repetition
  // compound: the subfields in primary-octet bit order (FX bits excluded), none for a spare bit
  std::vector<ItemRule> subfields{};
};

struct Uap {
  std::uint8_t category = 0;
  std::vector<ItemRule> items;  // items[frn - 1]
};

// One record's items by FRN (1-based): empty when absent.
struct Record {
  static constexpr std::size_t kMaxFrn = 63;
  std::array<Bytes, kMaxFrn + 1> items{};
  Bytes item(std::size_t frn) const { return frn <= kMaxFrn ? items[frn] : Bytes{}; }
  bool has(std::size_t frn) const { return !item(frn).empty(); }
};

struct DecodeCounts {
  std::uint64_t datagrams = 0;
  std::uint64_t blocks = 0;
  std::uint64_t records = 0;
  std::array<std::uint64_t, kDecodeErrorCount> errors{};
  std::uint64_t errors_total() const;
};

// Calls on_record(category, record) for every sound record of every block in the datagram;
// uaps gives each known category's profile. Never throws on bad input; counts it.
void decode_datagram(Bytes datagram, const std::vector<const Uap*>& uaps,
                     const std::function<void(std::uint8_t, const Record&)>& on_record,
                     DecodeCounts& counts);

// A recording of concatenated data blocks, cut at each block's LEN so that one bad block loses
// only itself: on_block gets each block (or, where LEN cannot be right, the rest).
void for_each_block(Bytes recording, const std::function<void(Bytes)>& on_block);

// Writing: a record from its items by FRN, and blocks of records.
class RecordWriter {
 public:
  // Items must be added in increasing FRN order.
  void add(std::size_t frn, Bytes item);
  // FSPEC and items.
  std::vector<std::uint8_t> finish() const;

 private:
  std::vector<std::size_t> frns_;
  std::vector<std::uint8_t> body_;
};

// Appends one data block (CAT, LEN, records) to out. Throws std::length_error beyond 65535.
void append_block(std::uint8_t category, const std::vector<std::vector<std::uint8_t>>& records,
                  std::vector<std::uint8_t>& out);

}  // namespace radreg::asterix
