// SPDX-License-Identifier: GPL-2.0-or-later
// The markup up to <AppendedData> is parsed by pugixml (what follows its '_' marker is payload:
// raw bytes that may hold '<' and '&'). Array payloads are decoded only for Points, Polys and Strips.
// Binary payload layout (VTK XML format): a header of UInt32/UInt64 words, then the data.
//   uncompressed: [byte count] data
//   zlib:         [nblocks, blocksize, lastblocksize, compsize_0 .. compsize_n-1] blocks
// In base64 the header and the data may be encoded as separate streams (VTK does that for
// compressed arrays), so the decoder accepts '=' padding in the middle of the text.
#include "pipeline/mesh/read_vtp.h"

#include <fmt/format.h>
#include <pugixml.hpp>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "common/files/read_file.h"
#include "pipeline/mesh/validate_mesh.h"
#include "pipeline/mesh/vtk_data.h"

namespace ae::mesh {
namespace {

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

  /// At most how many bytes are left (base64: 3 per 4 characters, whitespace counted too).
  [[nodiscard]] std::size_t max_left() const {
    const auto chars = static_cast<std::size_t>(end_ - p_);
    return b64_ ? chars / 4 * 3 + 3 + (have_ - pos_) : chars;
  }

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

using Type = VtkScalar;

std::optional<Type> parse_type(std::string_view t) {
  if (t == "Int8" || t == "Char") return Type::int8;
  if (t == "UInt8" || t == "UChar") return Type::uint8;
  if (t == "Int16") return Type::int16;
  if (t == "UInt16") return Type::uint16;
  if (t == "Int32") return Type::int32;
  if (t == "UInt32") return Type::uint32;
  if (t == "Int64") return Type::int64;
  if (t == "UInt64") return Type::uint64;
  if (t == "Float32") return Type::float32;
  if (t == "Float64") return Type::float64;
  return std::nullopt;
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
  Type type = Type::float32;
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
    if (*n > src.max_left())
      return fail(fmt::format("array data: header claims {} bytes but at most {} are left", *n, src.max_left()));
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
  if (*nblocks * word > src.max_left())
    return fail(fmt::format("compression header: {} blocks need {} bytes of block sizes but at most {} are left",
                            *nblocks, *nblocks * word, src.max_left()));
  std::vector<std::uint64_t> comp(static_cast<std::size_t>(*nblocks));
  for (auto& c : comp) {
    auto v = read_word("compressed block sizes");
    if (!v) return v.error();
    c = *v;
  }
  if (*nblocks == 0) return out;
  const std::uint64_t last = *last_size == 0 ? *block_size : *last_size;
  if (last > *block_size)
    return fail(fmt::format("compression header: last block of {} bytes is larger than the block size {}", last, *block_size));
  // Sizes are checked block by block before allocating: a block's bytes must be in the data, and
  // zlib inflates at most 1032:1, so the output grows only with what the file really holds.
  std::vector<unsigned char> cbuf;
  std::size_t pos = 0;
  for (std::size_t b = 0; b < comp.size(); ++b) {
    const std::uint64_t want = b + 1 == comp.size() ? last : *block_size;
    const std::string what = fmt::format("zlib block {} of {}", b, comp.size());
    if (comp[b] > src.max_left())
      return fail(fmt::format("{}: needs {} bytes but at most {} are left", what, comp[b], src.max_left()));
    if (want > comp[b] * 1032 + 64)
      return fail(fmt::format("{}: {} compressed bytes cannot inflate to {} bytes", what, comp[b], want));
    cbuf.resize(static_cast<std::size_t>(comp[b]));
    if (Status st = src.read(cbuf.data(), cbuf.size(), what.c_str()); !st) return st.error();
    out.resize(pos + static_cast<std::size_t>(want));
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
  const std::size_t size = vtk_scalar_size(a.type);
  if (bytes->size() % size != 0)
    return fail(fmt::format("{} bytes is not a whole number of {}-byte values", bytes->size(), size));
  values.resize(bytes->size() / size);
  const unsigned char* p = bytes->data();
  if (a.type == Type::float32 && !f.big_endian) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::uint32_t u = 0;
      std::memcpy(&u, p + 4 * i, 4);
      if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
      values[i] = std::bit_cast<float>(u);
    }
    return values;
  }
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = load_vtk_scalar(p + i * size, a.type, f.big_endian);
  return values;
}

struct Piece {
  std::uint64_t points = 0, polys = 0, strips = 0;
  int line = 0;
  std::optional<ArrayRef> point_array;
  std::optional<ArrayRef> poly_conn, poly_offsets, strip_conn, strip_offsets;
};

std::optional<std::string_view> attr(const pugi::xml_node& n, const char* name) {
  const pugi::xml_attribute a = n.attribute(name);
  if (!a) return std::nullopt;
  return std::string_view(a.value());
}

Result<std::uint64_t> count_attr(const pugi::xml_node& n, const char* name, int line, bool required) {
  const auto v = attr(n, name);
  if (!v) {
    if (!required) return std::uint64_t{0};
    return fail(fmt::format("line {}: <{}> has no {} attribute", line, n.name(), name));
  }
  std::uint64_t value = 0;
  const auto r = std::from_chars(v->data(), v->data() + v->size(), value);
  if (r.ec != std::errc{} || r.ptr != v->data() + v->size())
    return fail(fmt::format("line {}: <{}> {}=\"{}\" is not a count", line, n.name(), name, *v));
  return value;
}

Status add_cells(TriMesh& mesh, std::size_t base, std::size_t npoints, const std::vector<double>& conn,
                 const std::vector<double>& offsets, std::uint64_t ncells, bool strips, const char* what, int line) {
  if (offsets.size() < ncells)
    return fail(fmt::format("line {}: {} offsets has {} values for {} cells", line, what, offsets.size(), ncells));
  std::size_t start = 0;
  for (std::size_t c = 0; c < ncells; ++c) {
    const double e = offsets[c];
    if (!(e >= static_cast<double>(start) && e <= static_cast<double>(conn.size())))  // also NaN
      return fail(fmt::format("line {}: {} cell {} ends at offset {} (previous {}, connectivity size {})", line, what,
                              c, e, start, conn.size()));
    const auto stop = static_cast<std::size_t>(e);
    for (std::size_t k = start; k < stop; ++k) {
      if (!(conn[k] >= 0 && conn[k] < static_cast<double>(npoints)))  // also NaN
        return fail(fmt::format("line {}: {} cell {} references point {} but the piece has {} points", line, what, c,
                                conn[k], npoints));
    }
    auto id = [&](std::size_t k) { return static_cast<std::uint32_t>(base + static_cast<std::size_t>(conn[k])); };
    const std::size_t n = stop - start;
    const auto local = [&](std::size_t k) { return id(start + k); };
    if (strips) append_strip(mesh.triangles, n, local);
    else append_polygon(mesh.triangles, n, local);
    start = stop;
  }
  return ok();
}

class Document {
 public:
  explicit Document(std::string_view xml) : xml_{xml} {}

  [[nodiscard]] int line_of(std::ptrdiff_t offset) const {
    const auto end = static_cast<std::ptrdiff_t>(xml_.size());
    return 1 + static_cast<int>(std::count(xml_.begin(), xml_.begin() + std::clamp<std::ptrdiff_t>(offset, 0, end), '\n'));
  }
  [[nodiscard]] int line_of(const pugi::xml_node& n) const { return line_of(n.offset_debug()); }

  /// Parse the markup; the tree stays valid while this object lives.
  Status load(Format& f) {
    // The markup ends with the <AppendedData ...> start tag; after it come '_' and the payload.
    std::string_view markup = xml_;
    const std::size_t at = xml_.find("<AppendedData");
    std::size_t payload_from = std::string_view::npos;
    if (at != std::string_view::npos) {
      const std::size_t gt = xml_.find('>', at);
      if (gt == std::string_view::npos) return fail(fmt::format("line {}: unterminated <AppendedData> tag", line_of(static_cast<std::ptrdiff_t>(at))));
      markup = xml_.substr(0, gt + 1);
      payload_from = gt + 1;
    }
    const pugi::xml_parse_result r = doc_.load_buffer(markup.data(), markup.size(), pugi::parse_default, pugi::encoding_utf8);
    // A document that simply stops (cut before <AppendedData>'s payload, or truncated) keeps the
    // tree parsed so far: the checks below say what is missing.
    const bool ends_early = r.status == pugi::status_end_element_mismatch &&
                            static_cast<std::size_t>(r.offset) + 1 >= markup.size();
    if (r.status == pugi::status_no_document_element) return fail("no <VTKFile> element");
    if (!r && !ends_early) {
      std::string what = r.description();
      if (!what.empty()) what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
      return fail(fmt::format("line {}: malformed XML: {}", line_of(r.offset), what));
    }
    truncated_ = ends_early && payload_from == std::string_view::npos;
    root_ = doc_.document_element();
    if (!root_) return fail("no <VTKFile> element");
    const pugi::xml_node appended = root_.child("AppendedData");
    if (appended && payload_from != std::string_view::npos) {
      const int line = line_of(appended);
      const auto enc = attr(appended, "encoding");
      if (!enc) return fail(fmt::format("line {}: <AppendedData> has no encoding attribute", line));
      if (*enc == "base64") f.appended_base64 = true;
      else if (*enc != "raw") return fail(fmt::format("line {}: unknown AppendedData encoding \"{}\"", line, *enc));
      const std::size_t us = xml_.find('_', payload_from);
      if (us == std::string_view::npos) return fail(fmt::format("line {}: <AppendedData> has no '_' marker", line));
      f.appended = xml_.data() + us + 1;
      f.appended_end = xml_.data() + xml_.size();
    }
    return ok();
  }

  [[nodiscard]] const pugi::xml_node& root() const { return root_; }
  [[nodiscard]] bool truncated() const { return truncated_; }
  [[nodiscard]] int end_line() const { return line_of(static_cast<std::ptrdiff_t>(xml_.size())); }

 private:
  std::string_view xml_;
  pugi::xml_document doc_;
  pugi::xml_node root_;
  bool truncated_ = false;
};

Status read_format(const Document& doc, Format& f) {
  const pugi::xml_node& root = doc.root();
  const int line = doc.line_of(root);
  if (std::string_view(root.name()) != "VTKFile") return fail(fmt::format("line {}: root element is <{}>, not <VTKFile>", line, root.name()));
  const auto type = attr(root, "type");
  if (!type) return fail(fmt::format("line {}: <VTKFile> has no type attribute", line));
  if (*type != "PolyData") return fail(fmt::format("line {}: VTKFile type \"{}\" is not PolyData", line, *type));
  const auto order = attr(root, "byte_order").value_or("LittleEndian");
  if (order == "BigEndian") f.big_endian = true;
  else if (order != "LittleEndian") return fail(fmt::format("line {}: unknown byte_order \"{}\"", line, order));
  const auto header = attr(root, "header_type").value_or("UInt32");
  if (header == "UInt64") f.header64 = true;
  else if (header != "UInt32") return fail(fmt::format("line {}: unsupported header_type \"{}\"", line, header));
  if (const auto comp = attr(root, "compressor"); comp && !comp->empty()) {
    if (*comp != "vtkZLibDataCompressor")
      return fail(fmt::format("line {}: unsupported compressor \"{}\" (only vtkZLibDataCompressor)", line, *comp));
    f.zlib = true;
  }
  return ok();
}

Result<ArrayRef> array_ref(const Document& doc, const pugi::xml_node& n) {
  ArrayRef a;
  a.line = doc.line_of(n);
  const int line = a.line;
  a.name = attr(n, "Name").value_or("");
  const auto type = attr(n, "type");
  if (!type) return fail(fmt::format("line {}: <DataArray> has no type attribute", line));
  const auto t = parse_type(*type);
  if (!t) return fail(fmt::format("line {}: unsupported DataArray type \"{}\"", line, *type));
  a.type = *t;
  auto comps = count_attr(n, "NumberOfComponents", line, false);
  if (!comps) return comps.error();
  a.components = *comps == 0 ? 1 : static_cast<std::size_t>(*comps);
  const auto format = attr(n, "format");
  if (!format) return fail(fmt::format("line {}: <DataArray> has no format attribute", line));
  if (*format == "ascii") a.where = ArrayRef::Where::kAscii;
  else if (*format == "binary") a.where = ArrayRef::Where::kBinary;
  else if (*format == "appended") {
    a.where = ArrayRef::Where::kAppended;
    auto off = count_attr(n, "offset", line, true);
    if (!off) return off.error();
    a.offset = *off;
  } else {
    return fail(fmt::format("line {}: unknown DataArray format \"{}\"", line, *format));
  }
  a.text = n.child_value();
  return a;
}

Result<std::vector<Piece>> read_pieces(const Document& doc) {
  std::vector<Piece> pieces;
  for (const pugi::xml_node& poly : doc.root().children("PolyData")) {
    for (const pugi::xml_node& piece : poly.children("Piece")) {
      Piece p;
      p.line = doc.line_of(piece);
      auto np = count_attr(piece, "NumberOfPoints", p.line, true);
      if (!np) return np.error();
      auto npolys = count_attr(piece, "NumberOfPolys", p.line, false);
      if (!npolys) return npolys.error();
      auto nstrips = count_attr(piece, "NumberOfStrips", p.line, false);
      if (!nstrips) return nstrips.error();
      p.points = *np;
      p.polys = *npolys;
      p.strips = *nstrips;
      for (const pugi::xml_node& section : piece.children()) {
        const std::string_view sname = section.name();
        if (sname != "Points" && sname != "Polys" && sname != "Strips") continue;
        for (const pugi::xml_node& da : section.children("DataArray")) {
          auto a = array_ref(doc, da);
          if (!a) return a.error();
          if (sname == "Points") {
            if (!p.point_array) p.point_array = *a;
          } else {
            auto& conn = sname == "Polys" ? p.poly_conn : p.strip_conn;
            auto& offs = sname == "Polys" ? p.poly_offsets : p.strip_offsets;
            if (a->name == "connectivity") conn = *a;
            else if (a->name == "offsets") offs = *a;
          }
        }
      }
      pieces.push_back(p);
    }
  }
  return pieces;
}

Result<TriMesh> parse(std::string_view xml, const std::string& name) {
  Format f;
  Document doc{xml};
  if (Status st = doc.load(f); !st) return st.error();
  if (Status st = read_format(doc, f); !st) return st.error();
  auto parsed = read_pieces(doc);
  if (!parsed) return parsed.error();
  if (doc.truncated()) return fail(fmt::format("line {}: malformed XML: the document ends inside an element", doc.end_line()));
  const std::vector<Piece>& pieces = *parsed;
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
      if (p.points > v->size() / 3)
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
  auto mesh = parse(xml, name);
  if (!mesh) return files::content_error(mesh.error().context(fmt::format("failed to read \"{}\"", name)));
  return mesh;
}

Result<TriMesh> read_vtp(const std::filesystem::path& file) {
  auto bytes = files::read_file(file);
  if (!bytes) return bytes.error();
  return read_vtp_buffer(*bytes, file.string());
}

}  // namespace ae::mesh
