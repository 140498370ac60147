#pragma once
// Reading and writing triangle meshes (OBJ, OFF, PLY, STL). The file is parsed
// by our own strict, bounded parsers (io/mesh_parsers.h) into a plain triangle
// soup, so that validation (guide_surface.h) sees exactly what the file says,
// including faces that a half-edge structure would silently drop.

#include <array>
#include <string>
#include <vector>

#include "core/guide_surface.h"
#include "core/progress.h"
#include "core/triangle_soup.h"

namespace wm {

// Extensions this build reads and writes, lower case with the dot (".obj", ...).
const std::vector<std::string>& supportedMeshExtensions();
bool isSupportedMeshFile(const std::string& path);

// The largest mesh file read (a guide of tens of millions of triangles).
inline constexpr unsigned long long kMaxMeshFileBytes = 2ull << 30;

// Parses `path`, a regular file of at most kMaxMeshFileBytes, in double
// precision. Polygons with more than three corners are fan-triangulated.
// Throws WireMeshError naming the file: Io when it cannot be read (or is not a
// regular file), Parse when the format is wrong or truncated (with the line
// and what it holds), Validation for NaN or infinite coordinates, Cancelled
// when `progress` returns false. Reader notes are appended to `notes`.
TriangleSoup readTriangleSoup(const std::string& path, std::vector<std::string>* notes = nullptr,
                              const ProgressCallback& progress = {});

// A guide read from `path` and validated (GuideSurface::fromSoup); its
// messages start with the path. Reader notes and repairs go to `warnings`.
GuideSurface readGuideFile(const std::string& path, std::vector<std::string>* warnings = nullptr,
                           const ProgressCallback& progress = {});
// Writes the guide's geometry (not its weights) in the format of the extension.
void writeGuideFile(const GuideSurface& guide, const std::string& path);

// Writes the soup in the format given by the extension. OBJ, OFF and PLY are
// written as text with 17 significant digits (exact round trip of doubles); STL
// is binary (single precision, as the format is). The write is atomic
// (temporary file + rename). Throws WireMeshError(Io).
void writeTriangleSoup(const std::string& path, const TriangleSoup& soup);

}  // namespace wm
