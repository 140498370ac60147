#pragma once
// The project file (.wmd): versioned JSON holding the whole DocumentState.
//
//   { "format": "wiremesh-project", "version": 1,
//     "guide":   { "unit": "mm", "source": "...", "weights": [...],
//                  "embedded": { "vertices": [x,y,z,...], "faces": [a,b,c,...] }
//                  -- or -- "path": "relative/to/project.obj", "sha256": "..." },
//     "settings": { "edgeLength": ℓ, "shearLimit": γmax (rad), ... },
//     "curves":  [ { "name", "kind", "closed", "visible", "points": [...], "angles": [...] } ],
//     "nets":    [ { "name", "visible", "edgeLength", "topology", "period": [pi, pj],
//                    "positions": [x,y,z,...], "params": [i,j,...],
//                    "cells": [v0,v1,v2,v3,i,j,live, ...] } ] }
//
// Doubles are written in shortest round-trip form, so load(save(x)) == x.

#include <QJsonObject>
#include <QString>

#include "document/document.h"

namespace wm {

inline constexpr const char* kProjectFormatName = "wiremesh-project";
inline constexpr int kProjectFormatVersion = 1;

// Serializes the state. A guide with embed == false is written as a path
// relative to `projectDir` plus the SHA-256 of the file's bytes.
QJsonObject projectToJson(const DocumentState& state, const QString& projectDir);

// Parses the JSON; `fileName` starts every error message; `projectDir`
// resolves a referenced guide. Throws WireMeshError: Parse (wrong JSON or
// wrong field), Version (newer format), Io (guide missing), Mismatch (hash).
DocumentState projectFromJson(const QJsonObject& json, const QString& fileName, const QString& projectDir);

// Atomic save (temporary file + rename): a failed save leaves the previous
// file untouched. Throws WireMeshError(Io) or (Validation) for non-finite data.
void saveProject(const DocumentState& state, const QString& path);
DocumentState loadProject(const QString& path);

// Convenience: load into a document (replacing its state, clearing undo) and
// save from one (marking it clean and remembering the path).
void openProject(Document& doc, const QString& path);
void saveDocument(Document& doc, const QString& path);

// SHA-256 of a file's bytes as lower-case hex. Throws WireMeshError(Io).
std::string fileSha256(const QString& path);

}  // namespace wm
