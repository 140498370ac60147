#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/mesh_parsers.h"

namespace wm {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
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

TriangleSoup readTriangleSoup(const std::string& path, std::vector<std::string>* notes, const ProgressCallback& progress) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throwFileError(ErrorKind::Io, path, "no such file");
  if (fs::is_directory(path, ec)) throwFileError(ErrorKind::Io, path, "is a directory, not a mesh file");
  MeshFormat format;
  if (!meshFormatFromExtension(lowerExtension(path), &format))
    throwFileError(ErrorKind::Usage, path,
                   "unsupported mesh format '" + lowerExtension(path) + "' (use .obj, .off, .ply or .stl)");
  // A FIFO or a device (/dev/zero) would be read forever.
  if (!fs::is_regular_file(path, ec)) throwFileError(ErrorKind::Io, path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throwFileError(ErrorKind::Io, path, "cannot be read (" + ec.message() + ")");
  if (size == 0) throwFileError(ErrorKind::Parse, path, "file is empty");
  if (size > kMaxMeshFileBytes)
    throwFileError(ErrorKind::Usage, path,
                   "is " + std::to_string(size >> 20) + " MiB, more than the " + std::to_string(kMaxMeshFileBytes >> 20) +
                       " MiB a guide mesh may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throwFileError(ErrorKind::Io, path, std::string("cannot be opened for reading (") + std::strerror(errno) + ")");
  std::string bytes(static_cast<size_t>(size), '\0');
  // Read in slices so a large file can be cancelled while it loads (the
  // first half of the progress; parsing is the second).
  constexpr size_t kSlice = size_t(8) << 20;
  for (size_t at = 0; at < bytes.size(); at += kSlice) {
    const size_t n = std::min(kSlice, bytes.size() - at);
    if (!in.read(bytes.data() + at, static_cast<std::streamsize>(n)))
      throwFileError(ErrorKind::Io, path, "cannot be read to its end (it changed while it was read?)");
    if (progress && !progress(0.5 * static_cast<double>(at + n) / static_cast<double>(bytes.size())))
      throw WireMeshError(ErrorKind::Cancelled, path + ": reading cancelled");
  }
  const ProgressCallback second = progress ? ProgressCallback([&progress](double f) { return progress(0.5 + 0.5 * f); })
                                           : ProgressCallback();
  TriangleSoup soup = parseMesh(bytes, format, path, notes, second);
  soup.unit = declaredUnit(bytes);  // "# unit: m" and the like (core/length_unit.h)
  return soup;
}

namespace {

// Text writers of our own: OpenMesh 9's writers go through single-precision
// points, which would break the exact round trip of guide geometry.
void writeObj(std::ostream& out, const TriangleSoup& soup) {
  out << "# WireMesh Workbench guide: " << soup.vertices.size() << " vertices, " << soup.faces.size()
      << " faces\n";
  if (soup.unit) out << "# unit: " << unitSymbol(*soup.unit) << "\n";
  for (const Vec3& p : soup.vertices) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
}

void writeOff(std::ostream& out, const TriangleSoup& soup) {
  out << "OFF\n";
  if (soup.unit) out << "# unit: " << unitSymbol(*soup.unit) << "\n";
  out << soup.vertices.size() << ' ' << soup.faces.size() << " 0\n";
  for (const Vec3& p : soup.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

void writePly(std::ostream& out, const TriangleSoup& soup) {
  out << "ply\nformat ascii 1.0\ncomment WireMesh Workbench guide\n";
  if (soup.unit) out << "comment unit " << unitSymbol(*soup.unit) << "\n";
  out
      << "element vertex " << soup.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << soup.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : soup.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : soup.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

// Binary STL (little endian, as the format defines; x86 and ARM hosts are).
void writeStl(std::ostream& out, const TriangleSoup& soup) {
  char header[80] = {};
  const std::string title = std::string("WireMesh Workbench guide (binary STL)") +
                            (soup.unit ? std::string(" UNITS=") + unitSymbol(*soup.unit) : std::string());
  title.copy(header, sizeof header - 1);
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
  // Composed in memory, written whole (core/atomic_file.h): a failed or
  // killed export never leaves a half-written file where a good one was.
  const std::string ext = lowerExtension(path);
  std::ostringstream out(std::ios::binary);
  out.precision(17);  // shortest exact round trip of doubles needs ≤ 17 digits
  if (ext == ".obj") writeObj(out, soup);
  else if (ext == ".off") writeOff(out, soup);
  else if (ext == ".ply") writePly(out, soup);
  else writeStl(out, soup);
  writeFileAtomically(path, out.str());
}

GuideSurface readGuideFile(const std::string& path, std::vector<std::string>* warnings, const ProgressCallback& progress) {
  return GuideSurface::fromSoup(readTriangleSoup(path, warnings, progress), path, warnings);
}

void writeGuideFile(const GuideSurface& guide, const std::string& path) { writeTriangleSoup(path, guide.toSoup()); }

}  // namespace wm
