#include "io/mesh_io.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include <unistd.h>

#include "core/error.h"

namespace wm {
namespace {

using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::IO::BaseImporter;

// An OpenMesh importer that records the raw vertex and face lists. Every
// attribute a reader may offer (colours, normals, texture coordinates) is
// ignored: a guide surface is geometry only.
class SoupImporter final : public BaseImporter {
 public:
  explicit SoupImporter(TriangleSoup& soup) : soup_(soup) {}

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    return add_vertex(OpenMesh::Vec3d(p[0], p[1], p[2]));
  }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    soup_.vertices.emplace_back(p[0], p[1], p[2]);
    return VertexHandle(static_cast<int>(soup_.vertices.size()) - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3d(0, 0, 0)); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }

  FaceHandle add_face(const VHandles& ids) override {
    const int n = static_cast<int>(soup_.vertices.size());
    for (const VertexHandle& vh : ids) {
      if (vh.idx() < 0 || vh.idx() >= n) {
        ++badIndexFaces_;
        return FaceHandle();
      }
    }
    if (ids.size() < 3) {
      ++shortFaces_;
      return FaceHandle();
    }
    // Fan triangulation keeps the polygon's orientation.
    for (size_t k = 1; k + 1 < ids.size(); ++k) {
      soup_.faces.push_back({ids[0].idx(), ids[k].idx(), ids[k + 1].idx()});
    }
    return FaceHandle(static_cast<int>(soup_.faces.size()) - 1);
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }

  // Attributes we do not keep.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.idx() >= 0 && vh.idx() < static_cast<int>(soup_.vertices.size()))
      soup_.vertices[vh.idx()] = Vec3(p[0], p[1], p[2]);
  }
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

  size_t n_vertices() const override { return soup_.vertices.size(); }
  size_t n_faces() const override { return soup_.faces.size(); }
  size_t n_edges() const override { return 0; }

  int badIndexFaces() const { return badIndexFaces_; }
  int shortFaces() const { return shortFaces_; }

 private:
  TriangleSoup& soup_;
  int badIndexFaces_ = 0;
  int shortFaces_ = 0;
};

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// OpenMesh reports through the global omerr/omlog streams. While a file is
// read we send them to a buffer (instead of stderr) and turn the text into
// notes on the load; the mutex keeps concurrent reads from mixing messages.
class CapturedOpenMeshLog {
 public:
  CapturedOpenMeshLog() : lock_(mutex()) {
    omerr().disconnect(std::cerr);
    omlog().disconnect(std::cerr);
    omout().disconnect(std::cout);
    omerr().connect(buffer_);
    omlog().connect(buffer_);
    omout().connect(buffer_);
  }
  ~CapturedOpenMeshLog() {
    omerr().flush();
    omlog().flush();
    omout().flush();
    omerr().disconnect(buffer_);
    omlog().disconnect(buffer_);
    omout().disconnect(buffer_);
    omerr().connect(std::cerr);
  }
  std::vector<std::string> lines() {
    omerr().flush();
    omlog().flush();
    omout().flush();
    std::vector<std::string> out;
    std::istringstream in(buffer_.str());
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) out.push_back(line);
    }
    return out;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream buffer_;
};

// OpenMesh's OFF and PLY readers trust the counts in the header: a file cut
// short still yields that many vertices, read from a failed stream (garbage).
// Check that the data can hold what the header promises before reading.
// Returns an empty string when the file is long enough, else the problem.
std::string truncationProblem(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  if (ext == ".off") {
    std::string magic;
    in >> magic;
    if (magic.find("OFF") == std::string::npos || magic.find("BINARY") != std::string::npos) return {};
    std::string next;
    auto token = [&](std::string& t) {
      while (in >> t) {
        if (t[0] == '#') {
          std::string rest;
          std::getline(in, rest);
          continue;
        }
        return true;
      }
      return false;
    };
    if (!token(next)) return "the header has no vertex count";
    if (next == "BINARY") return {};
    long long nv = 0, nf = 0;
    try {
      nv = std::stoll(next);
      if (!token(next)) return "the header has no face count";
      nf = std::stoll(next);
    } catch (const std::exception&) {
      return "the header's counts are not numbers";
    }
    if (nv < 0 || nf < 0) return "the header's counts are negative";
    std::string edges;
    token(edges);
    long long tokens = 0;
    for (std::string t; token(t);) ++tokens;
    const long long needed = 3 * nv + 4 * nf;  // x y z per vertex; "3 a b c" per face at least
    if (tokens < needed)
      return "truncated: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
             " faces, but the file ends early";
    return {};
  }
  if (ext == ".ply") {
    std::string line, format;
    long long headerBytes = 0, minBytes = 0, minTokens = 0;
    struct Element {
      long long count = 0;
      int scalarBytes = 0, scalars = 0, lists = 0, listCountBytes = 0, listItemBytes = 0;
    };
    std::vector<Element> elements;
    auto typeSize = [](const std::string& t) {
      if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
      if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
      if (t == "double" || t == "float64") return 8;
      return 4;
    };
    while (std::getline(in, line)) {
      headerBytes += static_cast<long long>(line.size()) + 1;
      std::istringstream ls(line);
      std::string word;
      ls >> word;
      if (word == "format") ls >> format;
      else if (word == "element") {
        Element e;
        std::string name;
        ls >> name >> e.count;
        if (e.count < 0) return "an element count is negative";
        elements.push_back(e);
      } else if (word == "property" && !elements.empty()) {
        std::string type;
        ls >> type;
        if (type == "list") {
          std::string ct, it;
          ls >> ct >> it;
          ++elements.back().lists;
          elements.back().listCountBytes += typeSize(ct);
          elements.back().listItemBytes += 3 * typeSize(it);  // at least a triangle
        } else {
          ++elements.back().scalars;
          elements.back().scalarBytes += typeSize(type);
        }
      } else if (word == "end_header") {
        break;
      }
    }
    for (const Element& e : elements) {
      minTokens += e.count * (e.scalars + 4LL * e.lists);
      minBytes += e.count * (e.scalarBytes + e.listCountBytes + e.listItemBytes);
    }
    if (format == "ascii") {
      long long tokens = 0;
      for (std::string t; in >> t;) ++tokens;
      if (tokens < minTokens) return "truncated: the header announces more data than the file holds";
    } else {
      std::error_code ec;
      const auto size = static_cast<long long>(std::filesystem::file_size(path, ec));
      if (!ec && size - headerBytes < minBytes) return "truncated: the header announces more data than the file holds";
    }
    return {};
  }
  return {};
}

}  // namespace

const std::vector<std::string>& supportedMeshExtensions() {
  static const std::vector<std::string> exts = {".obj", ".off", ".ply", ".stl"};
  return exts;
}

bool isSupportedMeshFile(const std::string& path) {
  const auto& exts = supportedMeshExtensions();
  return std::find(exts.begin(), exts.end(), lowerExtension(path)) != exts.end();
}

TriangleSoup readTriangleSoup(const std::string& path, std::vector<std::string>* notes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throwFileError(ErrorKind::Io, path, "no such file");
  if (fs::is_directory(path, ec)) throwFileError(ErrorKind::Io, path, "is a directory, not a mesh file");
  if (!isSupportedMeshFile(path))
    throwFileError(ErrorKind::Usage, path,
                   "unsupported mesh format '" + lowerExtension(path) + "' (use .obj, .off, .ply or .stl)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throwFileError(ErrorKind::Io, path, "cannot be opened for reading");
  }
  if (fs::file_size(path, ec) == 0) throwFileError(ErrorKind::Parse, path, "file is empty");

  if (const std::string problem = truncationProblem(path, lowerExtension(path)); !problem.empty())
    throwFileError(ErrorKind::Parse, path, problem);

  TriangleSoup soup;
  SoupImporter importer(soup);
  OpenMesh::IO::Options options;
  bool ok = false;
  std::vector<std::string> log;
  {
    CapturedOpenMeshLog capture;
    try {
      ok = OpenMesh::IO::IOManager().read(path, importer, options);
    } catch (const std::exception& e) {
      ok = false;
      log.push_back(e.what());
    }
    auto captured = capture.lines();
    log.insert(log.end(), captured.begin(), captured.end());
  }
  auto joined = [&log]() {
    std::string s;
    for (size_t i = 0; i < log.size() && i < 3; ++i) s += (i ? "; " : " (") + log[i];
    return s.empty() ? s : s + ")";
  };
  if (!ok) {
    throwFileError(ErrorKind::Parse, path,
                   "not a valid " + lowerExtension(path).substr(1) + " file or truncated" + joined());
  }
  if (importer.badIndexFaces() > 0) {
    throwFileError(ErrorKind::Parse, path,
                   std::to_string(importer.badIndexFaces()) +
                       " face(s) refer to vertex indices that do not exist (wrong counts or corrupt file)");
  }
  if (notes) {
    if (importer.shortFaces() > 0)
      notes->push_back(path + ": ignored " + std::to_string(importer.shortFaces()) +
                       " face(s) with fewer than three corners");
    for (const auto& line : log) notes->push_back(path + ": reader: " + line);
  }
  return soup;
}

namespace {

// Text writers of our own: OpenMesh 9's writers go through single-precision
// points, which would break the exact round trip of guide geometry.
void writeObj(std::ostream& out, const TriangleSoup& soup) {
  out << "# WireMesh Workbench guide: " << soup.vertices.size() << " vertices, " << soup.faces.size()
      << " faces\n";
  for (const Vec3& p : soup.vertices) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
}

void writeOff(std::ostream& out, const TriangleSoup& soup) {
  out << "OFF\n" << soup.vertices.size() << ' ' << soup.faces.size() << " 0\n";
  for (const Vec3& p : soup.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

void writePly(std::ostream& out, const TriangleSoup& soup) {
  out << "ply\nformat ascii 1.0\ncomment WireMesh Workbench guide\n"
      << "element vertex " << soup.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << soup.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : soup.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

// Binary STL (little endian, as the format defines; x86 and ARM hosts are).
void writeStl(std::ostream& out, const TriangleSoup& soup) {
  char header[80] = "WireMesh Workbench guide (binary STL)";
  out.write(header, sizeof header);
  const std::uint32_t n = static_cast<std::uint32_t>(soup.faces.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : soup.faces) {
    const Vec3 &a = soup.vertices[f[0]], &b = soup.vertices[f[1]], &c = soup.vertices[f[2]];
    Vec3 nrm = (b - a).cross(c - a);
    if (nrm.norm() > 0) nrm.normalize();
    float rec[12];
    const Vec3* vs[4] = {&nrm, &a, &b, &c};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) rec[3 * k + d] = static_cast<float>((*vs[k])[d]);
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

}  // namespace

void writeTriangleSoup(const std::string& path, const TriangleSoup& soup) {
  if (!isSupportedMeshFile(path))
    throwFileError(ErrorKind::Usage, path,
                   "unsupported mesh format '" + lowerExtension(path) + "' (use .obj, .off, .ply or .stl)");
  for (const auto& f : soup.faces)
    for (int c : f)
      if (c < 0 || c >= static_cast<int>(soup.vertices.size()))
        throwFileError(ErrorKind::Validation, path, "cannot write a face that refers to a missing vertex");
  // Atomic: write a sibling temporary file, then rename it over the target, so
  // a failed export never leaves a half-written file where a good one was.
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".wm-partial-" +
                                                std::to_string(::getpid()));
  const std::string ext = lowerExtension(path);
  bool ok = false;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (out) {
      out.precision(17);  // shortest exact round trip of doubles needs ≤ 17 digits
      if (ext == ".obj") writeObj(out, soup);
      else if (ext == ".off") writeOff(out, soup);
      else if (ext == ".ply") writePly(out, soup);
      else writeStl(out, soup);
      out.flush();
      ok = static_cast<bool>(out);
    }
  }
  std::error_code ec;
  if (ok) {
    fs::rename(temp, target, ec);
    ok = !ec;
  }
  if (!ok) {
    fs::remove(temp, ec);
    throwFileError(ErrorKind::Io, path, "could not be written (directory missing or not writable?)");
  }
}

GuideSurface readGuideFile(const std::string& path, std::vector<std::string>* warnings) {
  return GuideSurface::fromSoup(readTriangleSoup(path, warnings), path, warnings);
}

void writeGuideFile(const GuideSurface& guide, const std::string& path) { writeTriangleSoup(path, guide.toSoup()); }

}  // namespace wm
