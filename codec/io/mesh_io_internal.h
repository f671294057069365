// Steps shared by the OBJ and PLY readers (not part of the public API).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "codec/geometry/mesh.h"
#include "codec/io/clean.h"
#include "codec/core/status.h"

namespace edmc::mesh_io {

// "<name>: " or "" for an empty name.
inline std::string Prefix(const std::string& name) { return name.empty() ? "" : name + ": "; }

// Parse a whole token, correctly rounded; a leading '+' is allowed, underflow gives 0 or a
// subnormal, "nan"/"inf" are accepted (callers check finiteness and name the element).
// nullptr on success, else why not: "is not a number", "overflows a float".
const char* ParseFloatToken(std::string_view token, float* out);
const char* ParseDoubleToken(std::string_view token, double* out);
// An integer token (leading '+' allowed); nullptr on success.
const char* ParseIntegerToken(std::string_view token, int64_t* out);

// Appends a polygon as a triangle fan (c0 c1 c2, c0 c2 c3, ...). Fewer than 3 corners count as
// one degenerate face and add nothing; more than 3 count as one triangulated polygon.
void AppendPolygon(std::span<const uint32_t> corners, Mesh* mesh, MeshCleanReport* report);

// The common tail of every reader: non-empty, ValidateMesh, CleanMesh, still non-empty.
// `parsed` holds what the parser already counted (triangulated polygons, faces with < 3
// corners); the total is added to *report.
Expected<Mesh> FinishMesh(Mesh mesh, const std::string& name, const MeshCleanReport& parsed,
                          MeshCleanReport* report);

}  // namespace edmc::mesh_io
