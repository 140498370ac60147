#include "io/mesh_parsers.h"

#include "core/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "core/error.h"

namespace wm {
namespace {

// ---------------------------------------------------------------- shared

// How often (in bytes) a parser reports progress and looks for a cancel.
constexpr size_t kProgressStride = size_t(1) << 20;

class Reporter {
 public:
  Reporter(const std::string& name, size_t total, const ProgressCallback& progress)
      : name_(name), total_(std::max<size_t>(total, 1)), progress_(progress) {}
  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throwFileError(ErrorKind::Parse, name_, where.empty() ? problem : where + ": " + problem);
  }
  // Well formed, but unusable as geometry (a NaN coordinate): Validation.
  [[noreturn]] void invalid(const std::string& where, const std::string& problem) const {
    throwFileError(ErrorKind::Validation, name_, where.empty() ? problem : where + ": " + problem);
  }
  // Called with the bytes consumed so far; cheap between strides.
  void at(size_t consumed) {
    if (!progress_ || consumed < next_) return;
    next_ = consumed + kProgressStride;
    if (!progress_(static_cast<double>(consumed) / static_cast<double>(total_)))
      throw WireMeshError(ErrorKind::Cancelled, name_ + ": reading cancelled");
  }
  const std::string& name() const { return name_; }

 private:
  const std::string& name_;
  size_t total_;
  const ProgressCallback& progress_;
  size_t next_ = 0;
};

// A token as it reads in a message: printable, at most 24 characters.
std::string shown(std::string_view t) {
  std::string out;
  for (char c : t.substr(0, 24)) out += (static_cast<unsigned char>(c) >= 32 && static_cast<unsigned char>(c) < 127) ? c : '?';
  if (t.size() > 24) out += "…";
  return "'" + out + "'";
}

// A coordinate: a finite number, or an error that says which and why.
double coordinate(const Reporter& rep, const std::string& where, std::string_view t) {
  double x = 0;
  if (!parseDouble(t, &x)) rep.fail(where, shown(t) + " is not a number");
  if (!std::isfinite(x)) rep.invalid(where, shown(t) + " is not a finite coordinate (NaN or infinite)");
  return x;
}

std::string lineAt(int line) { return "line " + std::to_string(line); }

// A number a binary file gave, as it reads in a message: a whole number as
// one, anything else (2.8e20, NaN) as read. A cast of a double beyond long
// long's range is undefined, and a hostile file supplies such numbers.
std::string numberText(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e15) return std::to_string(static_cast<long long>(v));
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Text split into lines and whitespace-separated tokens, with line numbers
// for messages. A NUL byte in a text format is refused: it is a binary file.
class TextLines {
 public:
  TextLines(std::string_view text, Reporter& rep) : text_(text), rep_(rep) {}

  // The next line's tokens (after `#` comments are cut when `comments`);
  // false at the end of the text.
  bool next(std::vector<std::string_view>* tokens, bool comments = true) {
    tokens->clear();
    if (pos_ >= text_.size()) return false;
    ++line_;
    const size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view l = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    rep_.at(pos_);
    if (l.find('\0') != std::string_view::npos) rep_.fail(lineAt(line_), "binary data (a NUL byte) in a text file");
    if (comments)
      if (const size_t hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
    size_t k = 0;
    while (k < l.size()) {
      while (k < l.size() && std::isspace(static_cast<unsigned char>(l[k]))) ++k;
      const size_t start = k;
      while (k < l.size() && !std::isspace(static_cast<unsigned char>(l[k]))) ++k;
      if (k > start) tokens->push_back(l.substr(start, k - start));
    }
    return true;
  }
  // The next line that has a token; false at the end.
  bool nextNonEmpty(std::vector<std::string_view>* tokens, bool comments = true) {
    while (next(tokens, comments))
      if (!tokens->empty()) return true;
    return false;
  }
  int line() const { return line_; }
  size_t remaining() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }
  size_t consumed() const { return std::min(pos_, text_.size()); }

 private:
  std::string_view text_;
  Reporter& rep_;
  size_t pos_ = 0;
  int line_ = 0;
};

// Faces with fewer than three corners are dropped; say how many.
void noteShortFaces(size_t count, const std::string& name, std::vector<std::string>* notes) {
  if (count && notes) notes->push_back(name + ": ignored " + std::to_string(count) + " face(s) with fewer than three corners");
}

// Fan triangulation keeps the polygon's orientation.
void addPolygon(const std::vector<int>& corners, TriangleSoup* soup) {
  for (size_t k = 1; k + 1 < corners.size(); ++k) soup->faces.push_back({corners[0], corners[k], corners[k + 1]});
}

// ---------------------------------------------------------------- OBJ

TriangleSoup parseObj(std::string_view bytes, Reporter& rep, std::vector<std::string>* notes) {
  TriangleSoup soup;
  TextLines lines(bytes, rep);
  std::vector<std::string_view> t;
  // Faces keep their corners as written (1-based, or negative: relative) until
  // every vertex is known: a face may name a vertex defined after it.
  struct Corner {
    long long index;
    int line;
  };
  std::vector<std::vector<Corner>> polygons;
  size_t shortFaces = 0;
  bool sawGeometry = false;
  while (lines.nextNonEmpty(&t)) {
    const std::string where = lineAt(lines.line());
    if (t[0] == "v") {
      if (t.size() < 4) rep.fail(where, "a vertex needs x y z");
      soup.vertices.emplace_back(coordinate(rep, where, t[1]), coordinate(rep, where, t[2]), coordinate(rep, where, t[3]));
      sawGeometry = true;
    } else if (t[0] == "f") {
      sawGeometry = true;
      std::vector<Corner> face;
      for (size_t k = 1; k < t.size(); ++k) {
        // "i", "i/t", "i//n" or "i/t/n": the vertex index is what comes first.
        const std::string_view ref = t[k].substr(0, t[k].find('/'));
        long long i = 0;
        if (!parseInteger(ref, &i) || i == 0)
          rep.fail(where, "face corner " + shown(t[k]) + " is not a vertex index (1-based, or negative: relative)");
        if (i < 0) {
          i += static_cast<long long>(soup.vertices.size()) + 1;  // −1: the last vertex so far
          if (i < 1) rep.fail(where, "face corner " + shown(t[k]) + " reaches before the first vertex");
        }
        face.push_back({i, lines.line()});
      }
      if (face.size() < 3) {
        ++shortFaces;
        continue;
      }
      polygons.push_back(std::move(face));
    }
    // Everything else (vt, vn, g, o, s, usemtl, mtllib, l, p, …) is not geometry of a surface.
  }
  if (!sawGeometry) rep.fail({}, "no vertex ('v') or face ('f') lines: not an OBJ mesh");
  const long long nv = static_cast<long long>(soup.vertices.size());
  std::vector<int> corners;
  for (const auto& face : polygons) {
    corners.clear();
    for (const Corner& c : face) {
      if (c.index > nv)
        rep.fail(lineAt(c.line), "a face refers to vertex " + std::to_string(c.index) + ", the file has " +
                                     std::to_string(nv) + " vertices");
      corners.push_back(static_cast<int>(c.index - 1));
    }
    addPolygon(corners, &soup);
  }
  noteShortFaces(shortFaces, rep.name(), notes);
  return soup;
}

// ---------------------------------------------------------------- OFF

TriangleSoup parseOff(std::string_view bytes, Reporter& rep, std::vector<std::string>* notes) {
  TextLines lines(bytes, rep);
  std::vector<std::string_view> t;
  if (!lines.nextNonEmpty(&t)) rep.fail({}, "no OFF header");
  // The keyword: OFF, with optional prefixes for per-vertex colours (C),
  // normals (N) and texture coordinates (ST); the counts may follow on the same line.
  const std::string_view keyword = t[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    rep.fail(lineAt(lines.line()), "the first word is " + shown(keyword) + ", not OFF: not an OFF file");
  if (keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
    rep.fail(lineAt(lines.line()), shown(keyword) + " is not a 3D OFF file (only x y z vertices are supported)");
  std::vector<std::string_view> counts(t.begin() + 1, t.end());
  if (!counts.empty() && counts[0] == "BINARY")
    rep.fail(lineAt(lines.line()), "binary OFF is not supported; save the mesh as ASCII OFF, PLY or STL");
  while (counts.size() < 2) {
    if (!lines.nextNonEmpty(&t)) rep.fail({}, "the header has no vertex and face counts");
    if (t[0] == "BINARY") rep.fail(lineAt(lines.line()), "binary OFF is not supported; save the mesh as ASCII OFF, PLY or STL");
    counts.insert(counts.end(), t.begin(), t.end());
  }
  const std::string where = lineAt(lines.line());
  long long nv = 0, nf = 0;
  if (!parseInteger(counts[0], &nv) || !parseInteger(counts[1], &nf))
    rep.fail(where, "the counts " + shown(counts[0]) + " " + shown(counts[1]) + " are not whole numbers");
  if (nv < 0 || nf < 0) rep.fail(where, "the vertex and face counts must not be negative");
  // Each vertex needs at least "0 0 0\n" and each face "0\n": a header that
  // promises more than the bytes can hold is refused before anything is allocated.
  const long double needed = 6.0L * nv + 2.0L * nf;
  if (needed > static_cast<long double>(lines.remaining()) + 1)  // + 1: the last line may lack its newline
    rep.fail(where, "truncated: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces, more than the " + std::to_string(lines.remaining()) + " bytes after it can hold");
  TriangleSoup soup;
  soup.vertices.reserve(static_cast<size_t>(nv));
  for (long long v = 0; v < nv; ++v) {
    if (!lines.nextNonEmpty(&t))
      rep.fail({}, "truncated: the file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
    const std::string at = lineAt(lines.line());
    if (t.size() < 3) rep.fail(at, "vertex " + std::to_string(v) + " needs x y z");
    soup.vertices.emplace_back(coordinate(rep, at, t[0]), coordinate(rep, at, t[1]), coordinate(rep, at, t[2]));
  }
  soup.faces.reserve(static_cast<size_t>(nf));
  size_t shortFaces = 0;
  std::vector<int> corners;
  for (long long f = 0; f < nf; ++f) {
    if (!lines.nextNonEmpty(&t))
      rep.fail({}, "truncated: the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const std::string at = lineAt(lines.line());
    long long n = 0;
    if (!parseInteger(t[0], &n) || n < 0) rep.fail(at, "face " + std::to_string(f) + " starts with " + shown(t[0]) + ", not a corner count");
    // The corners are on the face's line (colour values may follow them).
    if (n > static_cast<long long>(t.size()) - 1)
      rep.fail(at, "face " + std::to_string(f) + " announces " + std::to_string(n) + " corners, its line has " +
                       std::to_string(t.size() - 1) + " values");
    corners.clear();
    for (long long k = 1; k <= n; ++k) {
      long long i = 0;
      if (!parseInteger(t[k], &i)) rep.fail(at, "face " + std::to_string(f) + ": corner " + shown(t[k]) + " is not a vertex index");
      if (i < 0 || i >= nv)
        rep.fail(at, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) + ", the file has " +
                         std::to_string(nv) + " vertices (0 to " + std::to_string(nv - 1) + ")");
      corners.push_back(static_cast<int>(i));
    }
    if (corners.size() < 3) {
      ++shortFaces;
      continue;
    }
    addPolygon(corners, &soup);
  }
  noteShortFaces(shortFaces, rep.name(), notes);
  return soup;
}

// ---------------------------------------------------------------- PLY

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool plyType(std::string_view s, PlyType* t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},    {"uint8", PlyType::UInt8},
      {"short", PlyType::Int16},   {"int16", PlyType::Int16},     {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},
      {"int", PlyType::Int32},     {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64}, {"float64", PlyType::Float64}};
  for (const auto& [n, v] : names)
    if (s == n) {
      *t = v;
      return true;
    }
  return false;
}

size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 4;
}

bool plyIsInteger(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
  std::string name;
  bool isList = false;
  PlyType type = PlyType::Float32;       // the scalar's, or the list items'
  PlyType countType = PlyType::UInt8;    // a list's length
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
  int line = 0;
};

// Which value is read ("vertex 12 (x)"), spelt out only for a message: the
// readers are called once per value, so nothing is composed on success.
struct PlyValueName {
  const std::string& element;
  long long row;
  const std::string& property;
  std::string text() const { return element + " " + std::to_string(row) + " (" + property + ")"; }
};

// Binary values, read with the file's byte order, never past the end.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, size_t offset, bool bigEndian, Reporter& rep)
      : data_(data), pos_(offset), big_(bigEndian), rep_(rep) {}
  double read(PlyType t, const PlyValueName& what) {
    const size_t n = plySize(t);
    if (n > data_.size() - pos_)
      rep_.fail("byte " + std::to_string(pos_), "truncated: the file ends inside " + what.text());
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    if (big_) std::reverse(b, b + n);  // to little endian: x86 and ARM hosts are
    pos_ += n;
    rep_.at(pos_);
    switch (t) {
      case PlyType::Int8: return static_cast<int8_t>(b[0]);
      case PlyType::UInt8: return b[0];
      case PlyType::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::UInt16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::UInt32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  size_t remaining() const { return data_.size() - pos_; }
  size_t position() const { return pos_; }

 private:
  std::string_view data_;
  size_t pos_;
  bool big_;
  Reporter& rep_;
};

// ASCII PLY values: whitespace-separated across lines, each a whole number
// or a number as its property's type says.
class AsciiValues {
 public:
  AsciiValues(std::string_view data, size_t offset, int firstLine, Reporter& rep)
      : data_(data), pos_(offset), line_(firstLine), rep_(rep) {}
  double read(PlyType t, const PlyValueName& what) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) rep_.fail({}, "truncated: the file ends before " + what.text());
    const size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    rep_.at(pos_);
    const std::string_view tok = data_.substr(start, pos_ - start);
    if (tok.find('\0') != std::string_view::npos) rep_.fail(lineAt(line_), "binary data (a NUL byte) in an ASCII PLY file");
    if (plyIsInteger(t)) {
      long long v = 0;
      if (!parseInteger(tok, &v)) rep_.fail(lineAt(line_), what.text() + ": " + shown(tok) + " is not a whole number");
      return static_cast<double>(v);
    }
    double v = 0;
    if (!parseDouble(tok, &v)) rep_.fail(lineAt(line_), what.text() + ": " + shown(tok) + " is not a number");
    return v;
  }
  size_t remaining() const { return pos_ >= data_.size() ? 0 : data_.size() - pos_; }
  int line() const { return line_; }

 private:
  std::string_view data_;
  size_t pos_;
  int line_;
  Reporter& rep_;
};

template <class Values>
void readPlyBody(Values& in, const std::vector<PlyElement>& elements, bool ascii, Reporter& rep, TriangleSoup* soup,
                 size_t* shortFaces) {
  std::vector<int> corners;
  long long firstNonFinite = -1;
  for (const PlyElement& e : elements) {
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iList = -1;
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const PlyProperty& p = e.properties[k];
      if (isVertex && !p.isList) {
        if (p.name == "x") ix = k;
        if (p.name == "y") iy = k;
        if (p.name == "z") iz = k;
      }
      if (isFace && p.isList && (p.name == "vertex_indices" || p.name == "vertex_index")) iList = k;
    }
    if (isVertex && (ix < 0 || iy < 0 || iz < 0))
      rep.fail(lineAt(e.line), "the vertex element has no x, y and z properties");
    if (isFace && iList < 0) rep.fail(lineAt(e.line), "the face element has no vertex_indices list");
    // What the element's rows need at the least (a byte per binary value,
    // two characters per ASCII one), against what is left: a header that
    // promises more is refused before anything is allocated.
    size_t perRow = 0;
    for (const PlyProperty& p : e.properties) perRow += ascii ? 2 : plySize(p.isList ? p.countType : p.type);
    if (e.count > 0 && perRow == 0) rep.fail(lineAt(e.line), "the element '" + e.name + "' has rows but no properties");
    if (static_cast<long double>(e.count) * perRow > static_cast<long double>(in.remaining()) + (ascii ? 1 : 0))
      rep.fail(lineAt(e.line), "truncated: the header announces " + std::to_string(e.count) + " " + e.name +
                                   " rows, more than the " + std::to_string(in.remaining()) + " bytes of data can hold");
    if (isVertex) soup->vertices.reserve(soup->vertices.size() + static_cast<size_t>(e.count));
    for (long long r = 0; r < e.count; ++r) {
      Vec3 p = Vec3::Zero();
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const PlyProperty& q = e.properties[k];
        const PlyValueName what{e.name, r, q.name};
        if (!q.isList) {
          const double v = in.read(q.type, what);
          if (k == ix) p.x() = v;
          if (k == iy) p.y() = v;
          if (k == iz) p.z() = v;
          continue;
        }
        const double n = in.read(q.countType, what);
        const size_t itemBytes = ascii ? 2 : plySize(q.type);
        if (n < 0 || n != std::floor(n) || n * static_cast<double>(itemBytes) > static_cast<double>(in.remaining()) + (ascii ? 1 : 0))
          rep.fail({}, (n < 0 || n != std::floor(n) ? what.text() + ": a list length of " + std::to_string(n)
                                                    : "truncated: " + what.text() + " announces a list of " +
                                                          numberText(n) + " items, more than the " +
                                                          std::to_string(in.remaining()) + " bytes left hold"));
        if (k == iList) corners.clear();
        for (long long m = 0; m < static_cast<long long>(n); ++m) {
          const double v = in.read(q.type, what);
          if (k != iList) continue;
          if (v < 0 || v >= static_cast<double>(soup->vertices.size()) || v != std::floor(v))
            rep.fail({}, what.text() + " refers to vertex " + numberText(v) + ", the file has " +
                             std::to_string(soup->vertices.size()) + " vertices before it");
          corners.push_back(static_cast<int>(v));
        }
      }
      if (isVertex) {
        // Said once the whole file is read: a truncated file is reported as that.
        if (!isFinite(p) && firstNonFinite < 0) firstNonFinite = static_cast<long long>(soup->vertices.size());
        soup->vertices.push_back(p);
      }
      if (isFace) {
        if (corners.size() < 3) ++*shortFaces;
        else addPolygon(corners, soup);
      }
    }
  }
  if (firstNonFinite >= 0)
    rep.invalid({}, "vertex " + std::to_string(firstNonFinite) + " has a coordinate that is NaN or infinite");
}

TriangleSoup parsePly(std::string_view bytes, Reporter& rep, std::vector<std::string>* notes) {
  TextLines lines(bytes, rep);
  std::vector<std::string_view> t;
  if (!lines.next(&t, false) || t.size() != 1 || t[0] != "ply") rep.fail(lineAt(1), "the file does not start with 'ply'");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (lines.next(&t, false)) {
    const std::string where = lineAt(lines.line());
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      ended = true;
      break;
    }
    if (t[0] == "format") {
      if (t.size() < 2 || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        rep.fail(where, "the format is " + (t.size() < 2 ? std::string("missing") : shown(t[1])) +
                            ", not ascii, binary_little_endian or binary_big_endian");
      format = std::string(t[1]);
    } else if (t[0] == "element") {
      long long count = 0;
      if (t.size() != 3 || !parseInteger(t[2], &count) || count < 0)
        rep.fail(where, "an element needs a name and a count that is a whole number ≥ 0");
      elements.push_back(PlyElement{std::string(t[1]), count, {}, lines.line()});
    } else if (t[0] == "property") {
      if (elements.empty()) rep.fail(where, "a property before any element");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        if (!plyType(t[2], &p.countType) || !plyType(t[3], &p.type))
          rep.fail(where, "unknown list types " + shown(t[2]) + " " + shown(t[3]));
        if (!plyIsInteger(p.countType)) rep.fail(where, "a list's length type must be an integer type");
        p.isList = true;
        p.name = std::string(t[4]);
      } else if (t.size() == 3) {
        if (!plyType(t[1], &p.type)) rep.fail(where, "unknown property type " + shown(t[1]));
        p.name = std::string(t[2]);
      } else {
        rep.fail(where, "a property is 'property TYPE NAME' or 'property list COUNT-TYPE ITEM-TYPE NAME'");
      }
      elements.back().properties.push_back(std::move(p));
    } else {
      rep.fail(where, "unexpected header line starting with " + shown(t[0]));
    }
  }
  if (!ended) rep.fail({}, "the header never ends (no 'end_header' line)");
  if (format.empty()) rep.fail({}, "the header has no 'format' line");
  TriangleSoup soup;
  size_t shortFaces = 0;
  const size_t body = lines.consumed();
  if (format == "ascii") {
    AsciiValues in(bytes, body, lines.line() + 1, rep);
    readPlyBody(in, elements, true, rep, &soup, &shortFaces);
  } else {
    BinaryCursor in(bytes, body, format == "binary_big_endian", rep);
    readPlyBody(in, elements, false, rep, &soup, &shortFaces);
  }
  noteShortFaces(shortFaces, rep.name(), notes);
  return soup;
}

// ---------------------------------------------------------------- STL

// STL repeats each corner in every triangle; corners equal bit for bit are
// one vertex, so the guide is one connected surface again.
class CornerMerger {
 public:
  explicit CornerMerger(TriangleSoup* soup) : soup_(soup) {}
  int add(const Vec3& p) {
    std::array<uint64_t, 3> key;
    for (int k = 0; k < 3; ++k) {
      const double c = p[k] == 0 ? 0.0 : p[k];  // −0 and +0 are one corner
      std::memcpy(&key[k], &c, 8);
    }
    auto [it, added] = index_.try_emplace(key, static_cast<int>(soup_->vertices.size()));
    if (added) soup_->vertices.push_back(p);
    return it->second;
  }

 private:
  struct Hash {
    size_t operator()(const std::array<uint64_t, 3>& k) const {
      uint64_t h = 1469598103934665603ull;
      for (uint64_t x : k) h = (h ^ x) * 1099511628211ull;
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  TriangleSoup* soup_;
  std::unordered_map<std::array<uint64_t, 3>, int, Hash> index_;
};

TriangleSoup parseStlBinary(std::string_view bytes, Reporter& rep) {
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  const unsigned long long expected = 84ull + 50ull * n;
  if (expected != bytes.size())
    rep.fail({}, (expected > bytes.size() ? "truncated: " : "") + std::string("the header announces ") + std::to_string(n) +
                     " triangles (" + std::to_string(expected) + " bytes), the file has " + std::to_string(bytes.size()) +
                     " bytes");
  TriangleSoup soup;
  soup.faces.reserve(n);
  CornerMerger merge(&soup);
  for (uint32_t f = 0; f < n; ++f) {
    const char* tri = bytes.data() + 84 + 50ull * f;
    std::array<int, 3> corner;
    for (int k = 0; k < 3; ++k) {
      float c[3];
      std::memcpy(c, tri + 12 + 12 * k, 12);
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        rep.invalid("triangle " + std::to_string(f), "a corner is NaN or infinite");
      corner[k] = merge.add(Vec3(c[0], c[1], c[2]));
    }
    soup.faces.push_back(corner);
    rep.at(84 + 50ull * f);
  }
  return soup;
}

TriangleSoup parseStlAscii(std::string_view bytes, Reporter& rep) {
  TextLines lines(bytes, rep);
  std::vector<std::string_view> t;
  TriangleSoup soup;
  CornerMerger merge(&soup);
  if (!lines.nextNonEmpty(&t, false) || t[0] != "solid") rep.fail(lineAt(1), "an ASCII STL file starts with 'solid'");
  bool ended = false;
  std::vector<int> corners;
  while (lines.nextNonEmpty(&t, false)) {
    const std::string where = lineAt(lines.line());
    if (t[0] == "endsolid") {
      ended = true;
      break;
    }
    if (t[0] != "facet") rep.fail(where, "expected 'facet' or 'endsolid', got " + shown(t[0]));
    if (!lines.nextNonEmpty(&t, false) || t.size() != 2 || t[0] != "outer" || t[1] != "loop")
      rep.fail(lineAt(lines.line()), "expected 'outer loop'");
    corners.clear();
    for (;;) {
      if (!lines.nextNonEmpty(&t, false)) rep.fail({}, "truncated: the file ends inside a facet");
      const std::string at = lineAt(lines.line());
      if (t[0] == "endloop") break;
      if (t[0] != "vertex" || t.size() != 4) rep.fail(at, "expected 'vertex x y z' or 'endloop'");
      corners.push_back(merge.add(Vec3(coordinate(rep, at, t[1]), coordinate(rep, at, t[2]), coordinate(rep, at, t[3]))));
    }
    if (!lines.nextNonEmpty(&t, false) || t[0] != "endfacet") rep.fail(lineAt(lines.line()), "expected 'endfacet'");
    if (corners.size() < 3) rep.fail(where, "a facet with fewer than three vertices");
    addPolygon(corners, &soup);
  }
  if (!ended) rep.fail({}, "truncated: no 'endsolid'");
  return soup;
}

TriangleSoup parseStl(std::string_view bytes, Reporter& rep) {
  // A binary file's size is exactly 84 + 50n, and its 80-byte header may
  // itself begin with "solid": the size decides first.
  if (bytes.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84ull + 50ull * n == bytes.size()) return parseStlBinary(bytes, rep);
  }
  size_t k = 0;
  while (k < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[k]))) ++k;
  if (bytes.substr(k, 5) == "solid" && bytes.find('\0') == std::string_view::npos) return parseStlAscii(bytes, rep);
  if (bytes.size() < 84) rep.fail({}, "truncated: shorter than a binary STL header (84 bytes)");
  return parseStlBinary(bytes, rep);
}

}  // namespace

bool meshFormatFromExtension(const std::string& extension, MeshFormat* format) {
  std::string e = extension;
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (e == ".obj") *format = MeshFormat::Obj;
  else if (e == ".off") *format = MeshFormat::Off;
  else if (e == ".ply") *format = MeshFormat::Ply;
  else if (e == ".stl") *format = MeshFormat::Stl;
  else return false;
  return true;
}

TriangleSoup parseMesh(std::string_view bytes, MeshFormat format, const std::string& name, std::vector<std::string>* notes,
                       const ProgressCallback& progress) {
  Reporter rep(name, bytes.size(), progress);
  if (bytes.empty()) rep.fail({}, "file is empty");
  switch (format) {
    case MeshFormat::Obj: return parseObj(bytes, rep, notes);
    case MeshFormat::Off: return parseOff(bytes, rep, notes);
    case MeshFormat::Ply: return parsePly(bytes, rep, notes);
    case MeshFormat::Stl: return parseStl(bytes, rep);
  }
  rep.fail({}, "unknown mesh format");
}

}  // namespace wm
