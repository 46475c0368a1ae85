// SPDX-License-Identifier: GPL-2.0-or-later
// A small XML tag scanner (no DOM): we need the attributes of a handful of elements and the
// text of their DataArrays. Array payloads are decoded only for Points, Polys and Strips.
// Binary payload layout (VTK XML format): a header of UInt32/UInt64 words, then the data.
//   uncompressed: [byte count] data
//   zlib:         [nblocks, blocksize, lastblocksize, compsize_0 .. compsize_n-1] blocks
// In base64 the header and the data may be encoded as separate streams (VTK does that for
// compressed arrays), so the decoder accepts '=' padding in the middle of the text.
#include "pipeline/mesh/read_vtp.h"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "pipeline/mesh/file_bytes.h"
#include "pipeline/mesh/validate_mesh.h"

namespace ae::mesh {
namespace {

struct Attr {
  std::string_view name, value;
};

struct Tag {
  std::string_view name;
  std::vector<Attr> attrs;
  bool closing = false;
  bool self_closing = false;
  const char* after = nullptr;  // first byte after '>'
  std::size_t offset = 0;       // of '<', for line numbers

  [[nodiscard]] std::optional<std::string_view> attr(std::string_view n) const {
    for (const Attr& a : attrs)
      if (a.name == n) return a.value;
    return std::nullopt;
  }
};

class Scanner {
 public:
  explicit Scanner(std::string_view doc) : begin_{doc.data()}, p_{doc.data()}, end_{doc.data() + doc.size()} {}

  [[nodiscard]] int line_of(std::size_t offset) const {
    return 1 + static_cast<int>(std::count(begin_, begin_ + offset, '\n'));
  }
  [[nodiscard]] const char* begin() const { return begin_; }
  [[nodiscard]] const char* end() const { return end_; }

  /// The next element tag, skipping text, comments, declarations and processing instructions.
  /// Returns nullopt at end of input; sets error_ on malformed markup.
  std::optional<Tag> next() {
    for (;;) {
      const void* lt = std::memchr(p_, '<', static_cast<std::size_t>(end_ - p_));
      if (lt == nullptr) {
        p_ = end_;
        return std::nullopt;
      }
      p_ = static_cast<const char*>(lt);
      const std::size_t at = static_cast<std::size_t>(p_ - begin_);
      if (starts("<!--")) {
        if (!skip_past("-->")) return bad(at, "unterminated comment");
        continue;
      }
      if (starts("<?")) {
        if (!skip_past("?>")) return bad(at, "unterminated processing instruction");
        continue;
      }
      if (starts("<!")) {
        if (!skip_past(">")) return bad(at, "unterminated declaration");
        continue;
      }
      Tag tag;
      tag.offset = at;
      ++p_;
      if (p_ < end_ && *p_ == '/') {
        tag.closing = true;
        ++p_;
      }
      tag.name = name();
      if (tag.name.empty()) return bad(at, "malformed tag");
      for (;;) {
        space();
        if (p_ >= end_) return bad(at, fmt::format("unterminated <{}> tag", tag.name));
        if (*p_ == '>') {
          ++p_;
          break;
        }
        if (*p_ == '/' && p_ + 1 < end_ && p_[1] == '>') {
          tag.self_closing = true;
          p_ += 2;
          break;
        }
        Attr a;
        a.name = name();
        if (a.name.empty()) return bad(at, fmt::format("malformed attribute in <{}>", tag.name));
        space();
        if (p_ >= end_ || *p_ != '=') return bad(at, fmt::format("attribute {} of <{}> has no value", a.name, tag.name));
        ++p_;
        space();
        if (p_ >= end_ || (*p_ != '"' && *p_ != '\'')) return bad(at, fmt::format("attribute {} of <{}> is not quoted", a.name, tag.name));
        const char q = *p_++;
        const void* close = std::memchr(p_, q, static_cast<std::size_t>(end_ - p_));
        if (close == nullptr) return bad(at, fmt::format("attribute {} of <{}> is not terminated", a.name, tag.name));
        a.value = std::string_view(p_, static_cast<std::size_t>(static_cast<const char*>(close) - p_));
        p_ = static_cast<const char*>(close) + 1;
        tag.attrs.push_back(a);
      }
      tag.after = p_;
      return tag;
    }
  }

  /// Text from p_ up to the next '<' (an element's character content); p_ does not move.
  [[nodiscard]] std::string_view text() const {
    const void* lt = std::memchr(p_, '<', static_cast<std::size_t>(end_ - p_));
    const char* stop = lt != nullptr ? static_cast<const char*>(lt) : end_;
    return {p_, static_cast<std::size_t>(stop - p_)};
  }

  [[nodiscard]] const std::optional<std::string>& error() const { return error_; }

 private:
  bool starts(std::string_view s) const {
    return static_cast<std::size_t>(end_ - p_) >= s.size() && std::string_view(p_, s.size()) == s;
  }
  bool skip_past(std::string_view s) {
    const std::string_view rest(p_, static_cast<std::size_t>(end_ - p_));
    const std::size_t k = rest.find(s);
    if (k == std::string_view::npos) return false;
    p_ += k + s.size();
    return true;
  }
  void space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
  }
  std::string_view name() {
    const char* s = p_;
    while (p_ < end_ && (std::isalnum(static_cast<unsigned char>(*p_)) != 0 || *p_ == '_' || *p_ == ':' ||
                         *p_ == '-' || *p_ == '.'))
      ++p_;
    return {s, static_cast<std::size_t>(p_ - s)};
  }
  std::optional<Tag> bad(std::size_t at, const std::string& what) {
    error_ = fmt::format("line {}: {}", line_of(at), what);
    p_ = end_;
    return std::nullopt;
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  std::optional<std::string> error_;
};

// ---- payload sources -------------------------------------------------------------------------

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

/// Bytes of one array payload: raw bytes, or base64 text decoded on demand in 4-character groups.
class Source {
 public:
  static Source raw(const char* p, const char* end) { return Source{p, end, false}; }
  static Source base64(const char* p, const char* end) { return Source{p, end, true}; }

  /// Read exactly n bytes into out; error text names what ran short.
  Status read(unsigned char* out, std::size_t n, const char* what) {
    if (!b64_) {
      if (static_cast<std::size_t>(end_ - p_) < n)
        return fail(fmt::format("{}: need {} bytes but only {} are left", what, n, end_ - p_));
      std::memcpy(out, p_, n);
      p_ += n;
      return ok();
    }
    std::size_t done = 0;
    while (done < n) {
      if (have_ == pos_) {
        if (Status st = decode_group(); !st) return st;
        if (have_ == 0) return fail(fmt::format("{}: base64 data ends after {} of {} bytes", what, done, n));
      }
      const std::size_t k = std::min(n - done, have_ - pos_);
      std::memcpy(out + done, group_ + pos_, k);
      pos_ += k;
      done += k;
    }
    return ok();
  }

 private:
  Source(const char* p, const char* end, bool b64) : p_{p}, end_{end}, b64_{b64} {}

  /// Decode the next group of four base64 characters (whitespace skipped) into group_.
  Status decode_group() {
    have_ = pos_ = 0;
    int vals[4];
    int got = 0;
    int pad = 0;
    while (got < 4) {
      while (p_ < end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
      if (p_ >= end_ || *p_ == '<') break;
      const auto c = static_cast<unsigned char>(*p_++);
      if (c == '=') {
        vals[got++] = 0;
        ++pad;
        continue;
      }
      const int v = base64_value(c);
      if (v < 0 || pad > 0) return fail(fmt::format("bad base64 character '{}'", static_cast<char>(c)));
      vals[got++] = v;
    }
    if (got == 0) return ok();  // end of text
    if (got < 4 || pad > 2) return fail("bad base64: truncated group");
    const std::uint32_t w = (static_cast<std::uint32_t>(vals[0]) << 18) | (static_cast<std::uint32_t>(vals[1]) << 12) |
                            (static_cast<std::uint32_t>(vals[2]) << 6) | static_cast<std::uint32_t>(vals[3]);
    group_[0] = static_cast<unsigned char>(w >> 16);
    group_[1] = static_cast<unsigned char>(w >> 8);
    group_[2] = static_cast<unsigned char>(w);
    have_ = static_cast<std::size_t>(3 - pad);
    return ok();
  }

  const char* p_;
  const char* end_;
  bool b64_;
  unsigned char group_[3] = {0, 0, 0};
  std::size_t have_ = 0, pos_ = 0;
};

// ---- arrays --------------------------------------------------------------------------------

enum class Type { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kInt64, kUInt64, kFloat32, kFloat64 };

std::optional<Type> parse_type(std::string_view t) {
  if (t == "Int8" || t == "Char") return Type::kInt8;
  if (t == "UInt8" || t == "UChar") return Type::kUInt8;
  if (t == "Int16") return Type::kInt16;
  if (t == "UInt16") return Type::kUInt16;
  if (t == "Int32") return Type::kInt32;
  if (t == "UInt32") return Type::kUInt32;
  if (t == "Int64") return Type::kInt64;
  if (t == "UInt64") return Type::kUInt64;
  if (t == "Float32") return Type::kFloat32;
  if (t == "Float64") return Type::kFloat64;
  return std::nullopt;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::kInt8: case Type::kUInt8: return 1;
    case Type::kInt16: case Type::kUInt16: return 2;
    case Type::kInt32: case Type::kUInt32: case Type::kFloat32: return 4;
    case Type::kInt64: case Type::kUInt64: case Type::kFloat64: return 8;
  }
  return 1;
}

struct Format {
  bool big_endian = false;
  bool header64 = false;
  bool zlib = false;
  const char* appended = nullptr;  // first byte after '_'
  const char* appended_end = nullptr;
  bool appended_base64 = false;
};

struct ArrayRef {
  std::string_view name;
  Type type = Type::kFloat32;
  std::size_t components = 1;
  enum class Where { kAscii, kBinary, kAppended } where = Where::kAscii;
  std::string_view text;    // inline content
  std::uint64_t offset = 0;  // appended
  int line = 0;
};

std::uint64_t load_uint(const unsigned char* p, std::size_t size, bool big) {
  std::uint64_t v = 0;
  if (big)
    for (std::size_t i = 0; i < size; ++i) v = (v << 8) | p[i];
  else
    for (std::size_t i = size; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

double load_value(const unsigned char* p, Type t, bool big) {
  const std::uint64_t u = load_uint(p, type_size(t), big);
  switch (t) {
    case Type::kInt8: return static_cast<std::int8_t>(u);
    case Type::kUInt8: return static_cast<double>(u);
    case Type::kInt16: return static_cast<std::int16_t>(u);
    case Type::kUInt16: return static_cast<double>(u);
    case Type::kInt32: return static_cast<std::int32_t>(u);
    case Type::kUInt32: return static_cast<double>(u);
    case Type::kInt64: return static_cast<double>(static_cast<std::int64_t>(u));
    case Type::kUInt64: return static_cast<double>(u);
    case Type::kFloat32: return std::bit_cast<float>(static_cast<std::uint32_t>(u));
    case Type::kFloat64: return std::bit_cast<double>(u);
  }
  return 0.0;
}

/// The raw (decompressed) bytes of a binary or appended array.
Result<std::vector<unsigned char>> payload(Source src, const Format& f) {
  const std::size_t word = f.header64 ? 8 : 4;
  unsigned char buf[8];
  auto read_word = [&](const char* what) -> Result<std::uint64_t> {
    if (Status st = src.read(buf, word, what); !st) return st.error();
    return load_uint(buf, word, f.big_endian);
  };
  std::vector<unsigned char> out;
  if (!f.zlib) {
    auto n = read_word("array header");
    if (!n) return n.error();
    if (*n > (std::uint64_t{1} << 36)) return fail(fmt::format("array size {} is implausible", *n));
    out.resize(static_cast<std::size_t>(*n));
    if (Status st = src.read(out.data(), out.size(), "array data"); !st) return st.error();
    return out;
  }
  auto nblocks = read_word("compression header");
  if (!nblocks) return nblocks.error();
  auto block_size = read_word("compression header");
  if (!block_size) return block_size.error();
  auto last_size = read_word("compression header");
  if (!last_size) return last_size.error();
  if (*nblocks > (std::uint64_t{1} << 24) || *block_size > (std::uint64_t{1} << 32))
    return fail(fmt::format("compression header [{} blocks of {} bytes] is implausible", *nblocks, *block_size));
  std::vector<std::uint64_t> comp(static_cast<std::size_t>(*nblocks));
  for (auto& c : comp) {
    auto v = read_word("compressed block sizes");
    if (!v) return v.error();
    c = *v;
  }
  if (*nblocks == 0) return out;
  const std::uint64_t last = *last_size == 0 ? *block_size : *last_size;
  out.resize(static_cast<std::size_t>((*nblocks - 1) * *block_size + last));
  std::vector<unsigned char> cbuf;
  std::size_t pos = 0;
  for (std::size_t b = 0; b < comp.size(); ++b) {
    const std::uint64_t want = b + 1 == comp.size() ? last : *block_size;
    if (comp[b] > (std::uint64_t{1} << 33)) return fail(fmt::format("zlib block {} size {} is implausible", b, comp[b]));
    cbuf.resize(static_cast<std::size_t>(comp[b]));
    const std::string what = fmt::format("zlib block {} of {}", b, comp.size());
    if (Status st = src.read(cbuf.data(), cbuf.size(), what.c_str()); !st) return st.error();
    uLongf got = static_cast<uLongf>(want);
    const int rc = uncompress(out.data() + pos, &got, cbuf.data(), static_cast<uLong>(cbuf.size()));
    if (rc != Z_OK || got != want)
      return fail(fmt::format("{}: zlib {} (got {} of {} bytes)", what,
                              rc == Z_DATA_ERROR ? "data error" : rc == Z_BUF_ERROR ? "short or oversized block" : "error",
                              got, want));
    pos += static_cast<std::size_t>(want);
  }
  return out;
}

/// Decode an array to doubles (exact for indices and float coordinates).
Result<std::vector<double>> decode(const ArrayRef& a, const Format& f) {
  std::vector<double> values;
  if (a.where == ArrayRef::Where::kAscii) {
    const char* p = a.text.data();
    const char* end = p + a.text.size();
    for (;;) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p)) != 0) ++p;
      if (p >= end) break;
      const char* tok = p;
      while (p < end && std::isspace(static_cast<unsigned char>(*p)) == 0) ++p;
      double v = 0.0;
      auto r = std::from_chars(tok, p, v);
      if (r.ec == std::errc::result_out_of_range) r.ec = std::errc{};
      if (r.ec != std::errc{} || r.ptr != p)
        return fail(fmt::format("\"{}\" is not a number", std::string_view(tok, static_cast<std::size_t>(p - tok))));
      values.push_back(v);
    }
    return values;
  }
  Result<std::vector<unsigned char>> bytes = fail("unreachable");
  if (a.where == ArrayRef::Where::kBinary) {
    bytes = payload(Source::base64(a.text.data(), a.text.data() + a.text.size()), f);
  } else {
    if (f.appended == nullptr) return fail("format=\"appended\" but the file has no <AppendedData> section");
    if (a.offset > static_cast<std::uint64_t>(f.appended_end - f.appended))
      return fail(fmt::format("appended offset {} is beyond the end of the data", a.offset));
    const char* start = f.appended + a.offset;
    bytes = payload(f.appended_base64 ? Source::base64(start, f.appended_end) : Source::raw(start, f.appended_end), f);
  }
  if (!bytes) return bytes.error();
  const std::size_t size = type_size(a.type);
  if (bytes->size() % size != 0)
    return fail(fmt::format("{} bytes is not a whole number of {}-byte values", bytes->size(), size));
  values.resize(bytes->size() / size);
  const unsigned char* p = bytes->data();
  if (a.type == Type::kFloat32 && !f.big_endian) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::uint32_t u = 0;
      std::memcpy(&u, p + 4 * i, 4);
      if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
      values[i] = std::bit_cast<float>(u);
    }
    return values;
  }
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = load_value(p + i * size, a.type, f.big_endian);
  return values;
}

struct Piece {
  std::uint64_t points = 0, polys = 0, strips = 0;
  int line = 0;
  std::optional<ArrayRef> point_array;
  std::optional<ArrayRef> poly_conn, poly_offsets, strip_conn, strip_offsets;
};

Result<std::uint64_t> count_attr(const Tag& t, std::string_view attr, int line, bool required) {
  const auto v = t.attr(attr);
  if (!v) {
    if (!required) return std::uint64_t{0};
    return fail(fmt::format("line {}: <{}> has no {} attribute", line, t.name, attr));
  }
  std::uint64_t n = 0;
  const auto r = std::from_chars(v->data(), v->data() + v->size(), n);
  if (r.ec != std::errc{} || r.ptr != v->data() + v->size())
    return fail(fmt::format("line {}: <{}> {}=\"{}\" is not a count", line, t.name, attr, *v));
  return n;
}

Status add_cells(TriMesh& mesh, std::size_t base, std::size_t npoints, const std::vector<double>& conn,
                 const std::vector<double>& offsets, std::uint64_t ncells, bool strips, const char* what, int line) {
  if (offsets.size() < ncells)
    return fail(fmt::format("line {}: {} offsets has {} values for {} cells", line, what, offsets.size(), ncells));
  std::size_t start = 0;
  for (std::size_t c = 0; c < ncells; ++c) {
    const double e = offsets[c];
    if (e < static_cast<double>(start) || e > static_cast<double>(conn.size()))
      return fail(fmt::format("line {}: {} cell {} ends at offset {} (previous {}, connectivity size {})", line, what,
                              c, e, start, conn.size()));
    const auto stop = static_cast<std::size_t>(e);
    for (std::size_t k = start; k < stop; ++k) {
      if (conn[k] < 0 || conn[k] >= static_cast<double>(npoints))
        return fail(fmt::format("line {}: {} cell {} references point {} but the piece has {} points", line, what, c,
                                conn[k], npoints));
    }
    auto id = [&](std::size_t k) { return static_cast<std::uint32_t>(base + static_cast<std::size_t>(conn[k])); };
    const std::size_t n = stop - start;
    if (strips) {
      for (std::size_t k = 0; k + 2 < n; ++k) {
        std::uint32_t a = id(start + k), b = id(start + k + 1);
        const std::uint32_t cc = id(start + k + 2);
        if (a == b || b == cc || a == cc) continue;  // stitching triangle
        if (k % 2 == 1) std::swap(a, b);            // odd strip triangles are stored clockwise
        mesh.triangles.push_back({a, b, cc});
      }
    } else {
      for (std::size_t k = 1; k + 1 < n; ++k) mesh.triangles.push_back({id(start), id(start + k), id(start + k + 1)});
    }
    start = stop;
  }
  return ok();
}

Result<TriMesh> parse(std::string_view xml, const std::string& name) {
  Scanner sc{xml};
  Format f;
  std::vector<Piece> pieces;
  enum class Section { kNone, kPoints, kPolys, kStrips, kOther } section = Section::kNone;
  bool seen_root = false;
  for (;;) {
    std::optional<Tag> tag = sc.next();
    if (!tag) break;
    const int line = sc.line_of(tag->offset);
    if (!seen_root) {
      if (tag->closing || tag->name != "VTKFile") return fail(fmt::format("line {}: root element is <{}>, not <VTKFile>", line, tag->name));
      seen_root = true;
      const auto type = tag->attr("type");
      if (!type) return fail(fmt::format("line {}: <VTKFile> has no type attribute", line));
      if (*type != "PolyData") return fail(fmt::format("line {}: VTKFile type \"{}\" is not PolyData", line, *type));
      const auto order = tag->attr("byte_order").value_or("LittleEndian");
      if (order == "BigEndian") f.big_endian = true;
      else if (order != "LittleEndian") return fail(fmt::format("line {}: unknown byte_order \"{}\"", line, order));
      const auto header = tag->attr("header_type").value_or("UInt32");
      if (header == "UInt64") f.header64 = true;
      else if (header != "UInt32") return fail(fmt::format("line {}: unsupported header_type \"{}\"", line, header));
      if (const auto comp = tag->attr("compressor"); comp && !comp->empty()) {
        if (*comp != "vtkZLibDataCompressor")
          return fail(fmt::format("line {}: unsupported compressor \"{}\" (only vtkZLibDataCompressor)", line, *comp));
        f.zlib = true;
      }
      continue;
    }
    if (tag->name == "AppendedData" && !tag->closing) {
      const auto enc = tag->attr("encoding");
      if (!enc) return fail(fmt::format("line {}: <AppendedData> has no encoding attribute", line));
      if (*enc == "base64") f.appended_base64 = true;
      else if (*enc != "raw") return fail(fmt::format("line {}: unknown AppendedData encoding \"{}\"", line, *enc));
      const void* us = std::memchr(tag->after, '_', static_cast<std::size_t>(sc.end() - tag->after));
      if (us == nullptr) return fail(fmt::format("line {}: <AppendedData> has no '_' marker", line));
      f.appended = static_cast<const char*>(us) + 1;
      f.appended_end = sc.end();
      break;  // the rest is payload (raw bytes may contain '<')
    }
    if (tag->name == "Piece" && !tag->closing) {
      Piece p;
      p.line = line;
      auto np = count_attr(*tag, "NumberOfPoints", line, true);
      if (!np) return np.error();
      auto npolys = count_attr(*tag, "NumberOfPolys", line, false);
      if (!npolys) return npolys.error();
      auto nstrips = count_attr(*tag, "NumberOfStrips", line, false);
      if (!nstrips) return nstrips.error();
      p.points = *np;
      p.polys = *npolys;
      p.strips = *nstrips;
      pieces.push_back(p);
      section = Section::kNone;
      continue;
    }
    if (tag->name == "Points" || tag->name == "Polys" || tag->name == "Strips" || tag->name == "Verts" ||
        tag->name == "Lines" || tag->name == "PointData" || tag->name == "CellData" || tag->name == "FieldData") {
      if (tag->closing || tag->self_closing) section = Section::kNone;
      else section = tag->name == "Points" ? Section::kPoints
                   : tag->name == "Polys"  ? Section::kPolys
                   : tag->name == "Strips" ? Section::kStrips
                                           : Section::kOther;
      continue;
    }
    if (tag->name != "DataArray" || tag->closing) continue;
    if (section == Section::kNone || section == Section::kOther || pieces.empty()) continue;
    ArrayRef a;
    a.line = line;
    a.name = tag->attr("Name").value_or("");
    const auto type = tag->attr("type");
    if (!type) return fail(fmt::format("line {}: <DataArray> has no type attribute", line));
    const auto t = parse_type(*type);
    if (!t) return fail(fmt::format("line {}: unsupported DataArray type \"{}\"", line, *type));
    a.type = *t;
    auto comps = count_attr(*tag, "NumberOfComponents", line, false);
    if (!comps) return comps.error();
    a.components = *comps == 0 ? 1 : static_cast<std::size_t>(*comps);
    const auto format = tag->attr("format");
    if (!format) return fail(fmt::format("line {}: <DataArray> has no format attribute", line));
    if (*format == "ascii") a.where = ArrayRef::Where::kAscii;
    else if (*format == "binary") a.where = ArrayRef::Where::kBinary;
    else if (*format == "appended") {
      a.where = ArrayRef::Where::kAppended;
      auto off = count_attr(*tag, "offset", line, true);
      if (!off) return off.error();
      a.offset = *off;
    } else {
      return fail(fmt::format("line {}: unknown DataArray format \"{}\"", line, *format));
    }
    if (!tag->self_closing) a.text = sc.text();
    Piece& p = pieces.back();
    if (section == Section::kPoints) {
      if (!p.point_array) p.point_array = a;
    } else {
      auto& conn = section == Section::kPolys ? p.poly_conn : p.strip_conn;
      auto& offs = section == Section::kPolys ? p.poly_offsets : p.strip_offsets;
      if (a.name == "connectivity") conn = a;
      else if (a.name == "offsets") offs = a;
    }
  }
  if (sc.error()) return fail(*sc.error());
  if (!seen_root) return fail("no <VTKFile> element");
  if (pieces.empty()) return fail("no <Piece> element");

  TriMesh mesh;
  mesh.source = name;
  for (const Piece& p : pieces) {
    const std::size_t base = mesh.positions.size();
    if (p.points > 0) {
      if (!p.point_array) return fail(fmt::format("line {}: piece has {} points but no <Points> DataArray", p.line, p.points));
      const ArrayRef& a = *p.point_array;
      if (a.components != 3) return fail(fmt::format("line {}: Points have {} components, not 3", a.line, a.components));
      auto v = decode(a, f);
      if (!v) return v.error().context(fmt::format("line {}: Points", a.line));
      if (v->size() < p.points * 3)
        return fail(fmt::format("line {}: Points hold {} values but the piece has {} points", a.line, v->size(), p.points));
      for (std::size_t i = 0; i < p.points; ++i)
        mesh.positions.push_back({static_cast<float>((*v)[3 * i]), static_cast<float>((*v)[3 * i + 1]),
                                  static_cast<float>((*v)[3 * i + 2])});
    }
    struct Cells {
      const std::optional<ArrayRef>& conn;
      const std::optional<ArrayRef>& offs;
      std::uint64_t n;
      bool strips;
      const char* what;
    };
    for (const Cells& c : {Cells{p.poly_conn, p.poly_offsets, p.polys, false, "Polys"},
                           Cells{p.strip_conn, p.strip_offsets, p.strips, true, "Strips"}}) {
      if (c.n == 0) continue;
      if (!c.conn || !c.offs)
        return fail(fmt::format("line {}: piece has {} {} but no connectivity/offsets arrays", p.line, c.n, c.what));
      auto conn = decode(*c.conn, f);
      if (!conn) return conn.error().context(fmt::format("line {}: {} connectivity", c.conn->line, c.what));
      auto offs = decode(*c.offs, f);
      if (!offs) return offs.error().context(fmt::format("line {}: {} offsets", c.offs->line, c.what));
      if (Status st = add_cells(mesh, base, static_cast<std::size_t>(p.points), *conn, *offs, c.n, c.strips, c.what,
                                c.offs->line);
          !st)
        return st.error();
    }
  }
  if (Status st = validate_mesh(mesh); !st) return st.error();
  return mesh;
}

}  // namespace

Result<TriMesh> read_vtp_buffer(std::string_view xml, const std::string& name) {
  return parse(xml, name).context(fmt::format("failed to read \"{}\"", name));
}

Result<TriMesh> read_vtp(const std::filesystem::path& file) {
  auto bytes = read_file_bytes(file);
  if (!bytes) return bytes.error();
  return read_vtp_buffer(*bytes, file.string());
}

}  // namespace ae::mesh
