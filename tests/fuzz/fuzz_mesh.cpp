// Mesh files (OBJ, OFF, PLY ASCII and binary, STL ASCII and binary): the
// first byte picks the format, the rest is the file (io/mesh_parsers.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "core/guide_surface.h"
#include "io/mesh_parsers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const wm::MeshFormat formats[] = {wm::MeshFormat::Obj, wm::MeshFormat::Off, wm::MeshFormat::Ply, wm::MeshFormat::Stl};
  const wm::MeshFormat format = formats[data[0] % 4];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    std::vector<std::string> notes;
    wm::TriangleSoup soup = wm::parseMesh(bytes, format, "fuzz", &notes);
    // What parses goes on to validation, as a guide file does.
    if (soup.faces.size() < 20000) (void)wm::GuideSurface::fromSoup(std::move(soup), "fuzz", &notes);
  } catch (const wm::WireMeshError&) {
  }
  return 0;
}
