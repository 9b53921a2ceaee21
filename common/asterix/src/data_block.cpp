#include "radreg/asterix/data_block.hpp"

#include <stdexcept>

namespace radreg::asterix {
namespace {

constexpr std::array<std::string_view, kDecodeErrorCount> kErrorNames = {
    "short_block",
    "block_length_beyond_datagram",
    "block_length_too_small",
    "unknown_category",
    "fspec_past_end",
    "item_past_end",
    "item_beyond_uap",
    "undefined_subfield",
    "bad_explicit_length"};

struct Failure {
  DecodeError error;
};

// The length of the item that starts `rest` under `rule`; throws Failure.
std::size_t item_length(const ItemRule& rule, Bytes rest) {
  const auto need = [&](std::size_t n) {
    if (n > rest.size()) throw Failure{DecodeError::item_past_end};
  };
  switch (rule.kind) {
    case ItemRule::Kind::none:
      throw Failure{DecodeError::item_beyond_uap};
    case ItemRule::Kind::fixed:
      need(rule.size);
      return rule.size;
    case ItemRule::Kind::extended: {
      std::size_t n = 0;
      do {
        n += rule.size;
        need(n);
      } while ((rest[n - 1] & 0x01) != 0);
      return n;
    }
    case ItemRule::Kind::repetitive: {
      need(1);
      const std::size_t n = 1 + static_cast<std::size_t>(rest[0]) * rule.size;
      need(n);
      return n;
    }
    case ItemRule::Kind::explicit_length: {
      need(1);
      const std::size_t n = rest[0];
      if (n == 0) throw Failure{DecodeError::bad_explicit_length};
      need(n);
      return n;
    }
    case ItemRule::Kind::compound: {
      // The primary subfield: octets of 7 presence bits and FX.
      std::size_t primary = 0;
      do {
        ++primary;
        need(primary);
      } while ((rest[primary - 1] & 0x01) != 0);
      std::size_t n = primary;
      for (std::size_t octet = 0; octet < primary; ++octet) {
        for (int bit = 7; bit >= 1; --bit) {
          if ((rest[octet] & (1u << bit)) == 0) continue;
          const std::size_t index = octet * 7 + static_cast<std::size_t>(7 - bit);
          if (index >= rule.subfields.size() || rule.subfields[index].kind == ItemRule::Kind::none)
            throw Failure{DecodeError::undefined_subfield};
          n += item_length(rule.subfields[index], rest.subspan(n));
        }
      }
      return n;
    }
  }
  throw Failure{DecodeError::item_beyond_uap};
}

// Reads one record from the front of `block`; returns its length. Throws Failure.
std::size_t read_record(const Uap& uap, Bytes block, Record& record) {
  record = Record{};
  std::size_t fspec = 0;
  do {
    ++fspec;
    if (fspec > block.size()) throw Failure{DecodeError::fspec_past_end};
  } while ((block[fspec - 1] & 0x01) != 0);
  std::size_t at = fspec;
  for (std::size_t octet = 0; octet < fspec; ++octet) {
    for (int bit = 7; bit >= 1; --bit) {
      if ((block[octet] & (1u << bit)) == 0) continue;
      const std::size_t frn = octet * 7 + static_cast<std::size_t>(8 - bit);
      if (frn > uap.items.size() || frn > Record::kMaxFrn)
        throw Failure{DecodeError::item_beyond_uap};
      const std::size_t n = item_length(uap.items[frn - 1], block.subspan(at));
      record.items[frn] = block.subspan(at, n);
      at += n;
    }
  }
  return at;
}

}  // namespace

std::string_view to_string(DecodeError e) { return kErrorNames[static_cast<std::size_t>(e)]; }

std::uint64_t DecodeCounts::errors_total() const {
  std::uint64_t n = 0;
  for (auto e : errors) n += e;
  return n;
}

void for_each_block(Bytes recording, const std::function<void(Bytes)>& on_block) {
  std::size_t at = 0;
  while (at < recording.size()) {
    std::size_t n = recording.size() - at;
    if (n >= 3) {
      const std::size_t len =
          (static_cast<std::size_t>(recording[at + 1]) << 8) | recording[at + 2];
      if (len >= 3 && len <= n) n = len;
    }
    on_block(recording.subspan(at, n));
    at += n;
  }
}

void decode_datagram(Bytes datagram, const std::vector<const Uap*>& uaps,
                     const std::function<void(std::uint8_t, const Record&)>& on_record,
                     DecodeCounts& counts) {
  ++counts.datagrams;
  const auto count = [&](DecodeError e) { ++counts.errors[static_cast<std::size_t>(e)]; };
  Record record;
  while (!datagram.empty()) {
    if (datagram.size() < 3) {
      count(DecodeError::short_block);
      return;
    }
    const std::uint8_t category = datagram[0];
    const std::size_t length = (static_cast<std::size_t>(datagram[1]) << 8) | datagram[2];
    if (length < 3) {
      count(DecodeError::block_length_too_small);
      return;  // nothing after it can be found
    }
    if (length > datagram.size()) {
      count(DecodeError::block_length_beyond_datagram);
      return;
    }
    ++counts.blocks;
    Bytes block = datagram.subspan(3, length - 3);
    datagram = datagram.subspan(length);
    const Uap* uap = nullptr;
    for (const Uap* u : uaps) {
      if (u->category == category) uap = u;
    }
    if (uap == nullptr) {
      count(DecodeError::unknown_category);
      continue;
    }
    try {
      while (!block.empty()) {
        const std::size_t n = read_record(*uap, block, record);
        ++counts.records;
        on_record(category, record);
        block = block.subspan(n);
      }
    } catch (const Failure& f) {
      count(f.error);  // the rest of this block cannot be delimited
    }
  }
}

void RecordWriter::add(std::size_t frn, Bytes item) {
  if (frn == 0 || frn > Record::kMaxFrn || (!frns_.empty() && frn <= frns_.back()))
    throw std::invalid_argument("RecordWriter::add: FRNs must increase, within 1..63");
  frns_.push_back(frn);
  body_.insert(body_.end(), item.begin(), item.end());
}

std::vector<std::uint8_t> RecordWriter::finish() const {
  const std::size_t last = frns_.empty() ? 1 : frns_.back();
  const std::size_t octets = (last + 6) / 7;
  std::vector<std::uint8_t> out(octets, 0);
  for (std::size_t frn : frns_) {
    const std::size_t octet = (frn - 1) / 7;
    out[octet] |= static_cast<std::uint8_t>(1u << (7 - (frn - 1) % 7));
  }
  for (std::size_t i = 0; i + 1 < octets; ++i) out[i] |= 0x01;  // FX: another octet follows
  out.insert(out.end(), body_.begin(), body_.end());
  return out;
}

void append_block(std::uint8_t category, const std::vector<std::vector<std::uint8_t>>& records,
                  std::vector<std::uint8_t>& out) {
  std::size_t length = 3;
  for (const auto& r : records) length += r.size();
  if (length > 0xffff) throw std::length_error("an ASTERIX data block holds at most 65535 octets");
  out.push_back(category);
  out.push_back(static_cast<std::uint8_t>(length >> 8));
  out.push_back(static_cast<std::uint8_t>(length & 0xff));
  for (const auto& r : records) out.insert(out.end(), r.begin(), r.end());
}

}  // namespace radreg::asterix
