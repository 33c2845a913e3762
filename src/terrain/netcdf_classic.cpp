// SPDX-License-Identifier: MIT
// Follows the NetCDF Classic Format Specification (Unidata), including CDF-5's 64-bit counts.
#include "terrain/netcdf_classic.h"

#include <limits>

namespace auvplan::terrain {
namespace {

constexpr std::uint32_t kDimensionTag = 0x0A;
constexpr std::uint32_t kVariableTag = 0x0B;
constexpr std::uint32_t kAttributeTag = 0x0C;

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, int version) : b_(bytes), version_(version) {}

  bool u32(std::uint32_t& v) {
    if (pos_ + 4 > b_.size()) return false;
    v = (std::uint32_t{b_[pos_]} << 24) | (std::uint32_t{b_[pos_ + 1]} << 16) |
        (std::uint32_t{b_[pos_ + 2]} << 8) | std::uint32_t{b_[pos_ + 3]};
    pos_ += 4;
    return true;
  }
  bool u64(std::uint64_t& v) {
    std::uint32_t hi = 0, lo = 0;
    if (!u32(hi) || !u32(lo)) return false;
    v = (std::uint64_t{hi} << 32) | lo;
    return true;
  }
  // NON_NEG: 4 bytes in CDF-1 and CDF-2, 8 in CDF-5.
  bool count(std::uint64_t& v) {
    if (version_ == 5) return u64(v);
    std::uint32_t x = 0;
    if (!u32(x)) return false;
    v = x;
    return true;
  }
  // OFFSET: 4 bytes in CDF-1, 8 otherwise.
  bool offset(std::uint64_t& v) {
    if (version_ != 1) return u64(v);
    std::uint32_t x = 0;
    if (!u32(x)) return false;
    v = x;
    return true;
  }
  bool skip_padded(std::uint64_t n) {
    const std::uint64_t padded = (n + 3) / 4 * 4;
    if (padded < n || padded > b_.size() - pos_) return false;
    pos_ += static_cast<std::size_t>(padded);
    return true;
  }
  bool name(std::string& out) {
    std::uint64_t n = 0;
    if (!count(n) || n > b_.size() - pos_) return false;
    out.assign(reinterpret_cast<const char*>(b_.data() + pos_), static_cast<std::size_t>(n));
    return skip_padded(n);
  }
  // A list's header: ABSENT (two zeros) or TAG nelems.
  bool list(std::uint32_t tag, std::uint64_t& n) {
    std::uint32_t t = 0;
    if (!u32(t) || !count(n)) return false;
    return (t == 0 && n == 0) || t == tag;
  }
  bool attributes() {
    std::uint64_t n = 0;
    if (!list(kAttributeTag, n)) return false;
    for (std::uint64_t i = 0; i < n; ++i) {
      std::string ignored;
      std::uint32_t type = 0;
      std::uint64_t values = 0;
      if (!name(ignored) || !u32(type) || !count(values)) return false;
      const int size = type_size(type);
      if (size == 0 || values > std::numeric_limits<std::uint64_t>::max() / 8) return false;
      if (!skip_padded(values * static_cast<std::uint64_t>(size))) return false;
    }
    return true;
  }
  static int type_size(std::uint32_t type) {
    switch (type) {
      case 1:
      case 2:
      case 7:
        return 1;  // byte, char, ubyte
      case 3:
      case 8:
        return 2;  // short, ushort
      case 4:
      case 5:
      case 9:
        return 4;  // int, float, uint
      case 6:
      case 10:
      case 11:
        return 8;  // double, int64, uint64
      default:
        return 0;
    }
  }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
  int version_;
};

// a × b, false on overflow.
bool mul(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return false;
  out = a * b;
  return true;
}

}  // namespace

std::optional<NetcdfClassicLayout> parse_netcdf_classic_header(std::span<const std::uint8_t> head) {
  if (head.size() < 8 || head[0] != 'C' || head[1] != 'D' || head[2] != 'F') return std::nullopt;
  NetcdfClassicLayout layout;
  layout.version = head[3];
  if (layout.version != 1 && layout.version != 2 && layout.version != 5) return std::nullopt;
  Reader r(head.subspan(4), layout.version);
  std::uint64_t numrecs = 0;
  if (!r.count(numrecs)) return std::nullopt;
  const std::uint64_t streaming = layout.version == 5 ? ~std::uint64_t{0} : 0xFFFFFFFFu;
  if (numrecs == streaming) return std::nullopt;

  std::uint64_t ndims = 0;
  if (!r.list(kDimensionTag, ndims)) return std::nullopt;
  std::vector<std::pair<std::string, std::uint64_t>> dims;
  for (std::uint64_t i = 0; i < ndims; ++i) {
    std::string n;
    std::uint64_t length = 0;
    if (!r.name(n) || !r.count(length)) return std::nullopt;
    dims.emplace_back(std::move(n), length);
  }
  if (!r.attributes()) return std::nullopt;

  std::uint64_t nvars = 0;
  if (!r.list(kVariableTag, nvars)) return std::nullopt;
  std::uint64_t record_size = 0;  // bytes of one record: every record variable's slice
  for (std::uint64_t i = 0; i < nvars; ++i) {
    NetcdfVariable v;
    std::uint64_t rank = 0;
    if (!r.name(v.name) || !r.count(rank) || rank > dims.size() + 1) return std::nullopt;
    std::uint64_t slice = 1;  // values per record (record variables) or in all
    for (std::uint64_t k = 0; k < rank; ++k) {
      std::uint64_t id = 0;
      if (!r.count(id) || id >= dims.size()) return std::nullopt;
      const auto& [dim_name, length] = dims[static_cast<std::size_t>(id)];
      v.dimensions.push_back(dim_name);
      if (length == 0) {
        if (k != 0) return std::nullopt;  // only the first dimension may be the record one
        v.record = true;
        v.shape.push_back(numrecs);
      } else {
        v.shape.push_back(length);
        if (!mul(slice, length, slice)) return std::nullopt;
      }
    }
    std::uint32_t type = 0;
    std::uint64_t vsize = 0;
    if (!r.attributes() || !r.u32(type) || !r.count(vsize) || !r.offset(v.begin)) {
      return std::nullopt;
    }
    v.type_size = Reader::type_size(type);
    if (v.type_size == 0) return std::nullopt;
    v.type = static_cast<int>(type);
    std::uint64_t slice_bytes = 0;
    if (!mul(slice, static_cast<std::uint64_t>(v.type_size), slice_bytes)) return std::nullopt;
    v.end = slice_bytes;  // completed below, once the record size is known
    if (v.record) record_size += (slice_bytes + 3) / 4 * 4;
    layout.variables.push_back(std::move(v));
  }
  std::size_t record_vars = 0;
  for (const auto& v : layout.variables) record_vars += v.record ? 1 : 0;
  for (auto& v : layout.variables) {
    const std::uint64_t slice_bytes = v.end;
    if (!v.record) {
      v.end = v.begin + slice_bytes;
    } else if (numrecs == 0) {
      v.end = v.begin;
    } else {
      // A lone record variable is stored without padding between records.
      const std::uint64_t stride = record_vars == 1 ? slice_bytes : record_size;
      std::uint64_t before_last = 0;
      if (!mul(numrecs - 1, stride, before_last)) return std::nullopt;
      v.end = v.begin + before_last + slice_bytes;
    }
    if (v.end < v.begin) return std::nullopt;
    layout.required_bytes = std::max(layout.required_bytes, v.end);
  }
  return layout;
}

}  // namespace auvplan::terrain
