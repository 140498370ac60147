#pragma once
// Strict, bounded parsers of the mesh formats a guide comes in: OBJ, OFF, PLY
// (ASCII, binary little and big endian) and STL (ASCII and binary), from the
// file's bytes in memory.
//
// Mesh files come from anywhere, so nothing in them is trusted: every count,
// valence and list length is checked against the bytes that are left before
// anything is allocated, every number is parsed in full (locale-independent,
// double precision), a header that never ends is an error at the end of the
// data, and every problem is reported with the file's name and the line (or
// byte offset) and what it holds. None of them can abort the process or read
// past the data, which is why they replace OpenMesh's readers (those trust the
// header's counts, assert on malformed faces and parse single precision).
// tests/fuzz runs them under libFuzzer.

#include <string>
#include <string_view>
#include <vector>

#include "core/progress.h"
#include "core/triangle_soup.h"

namespace wm {

enum class MeshFormat { Obj, Off, Ply, Stl };

// The format an extension names (".obj", case-insensitive); false if none.
bool meshFormatFromExtension(const std::string& extension, MeshFormat* format);

// Parses `bytes` as `format`. Polygons are fan-triangulated (their
// orientation kept); STL corners that are equal bit for bit become one
// vertex. Faces with fewer than three corners are dropped with a note.
// Throws WireMeshError(Parse) whose message starts with `name` and says where
// and what, WireMeshError(Cancelled) when `progress` returns false.
TriangleSoup parseMesh(std::string_view bytes, MeshFormat format, const std::string& name,
                       std::vector<std::string>* notes = nullptr, const ProgressCallback& progress = {});

}  // namespace wm
