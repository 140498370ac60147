#pragma once
// Reading and writing triangle meshes (OBJ, OFF, PLY, STL) through OpenMesh's
// IO, without OpenMesh's topology in between: the file is parsed into a plain
// triangle soup so that validation (guide_surface.h) sees exactly what the file
// says, including faces that a half-edge structure would silently drop.

#include <array>
#include <string>
#include <vector>

#include "core/guide_surface.h"
#include "core/triangle_soup.h"

namespace wm {

// Extensions this build reads and writes, lower case with the dot (".obj", ...).
const std::vector<std::string>& supportedMeshExtensions();
bool isSupportedMeshFile(const std::string& path);

// Parses `path`. Polygons with more than three corners are fan-triangulated.
// Throws WireMeshError naming the file: Io when it cannot be read, Parse when
// the format is wrong or truncated, or when a face names a vertex that does not
// exist. Reader diagnostics are appended to `notes` when given.
TriangleSoup readTriangleSoup(const std::string& path, std::vector<std::string>* notes = nullptr);

// A guide read from `path` and validated (GuideSurface::fromSoup); its
// messages start with the path. Reader notes and repairs go to `warnings`.
GuideSurface readGuideFile(const std::string& path, std::vector<std::string>* warnings = nullptr);
// Writes the guide's geometry (not its weights) in the format of the extension.
void writeGuideFile(const GuideSurface& guide, const std::string& path);

// Writes the soup in the format given by the extension. OBJ, OFF and PLY are
// written as text with 17 significant digits (exact round trip of doubles); STL
// is binary (single precision, as the format is). The write is atomic
// (temporary file + rename). Throws WireMeshError(Io).
void writeTriangleSoup(const std::string& path, const TriangleSoup& soup);

}  // namespace wm
