// Reading and writing single mesh files: Wavefront OBJ (v/f lines, our own strict parser) and PLY
// (ascii, binary little and big endian, our own reader). Every reader validates and then cleans
// (codec/io/clean.h), so what comes out is a triangle mesh the codec can use as is.
//
// The readers are safe on untrusted input: every count is checked against the bytes left
// before anything is allocated, every index is range-checked, and errors are values
// (kBadInput, "<path>: <what>", naming the line / element / field at fault).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "codec/geometry/mesh.h"
#include "codec/io/clean.h"
#include "codec/core/status.h"

namespace edmc {

// Reads .obj or .ply (chosen by extension, case-insensitive), validates, then cleans; the
// cleaning counts are *added* to *report (may be null). kBadInput "<path>: <what>" on a
// missing/unreadable file, unknown extension, empty mesh (no vertices, no faces, or none left
// after cleaning), face index that is 0, negative (OBJ relative indices are not supported) or
// out of range, NaN/Inf or unparsable coordinate, a PLY header that promises more data than
// the file holds or absurd counts, or an unsupported PLY layout. Polygons are fan-triangulated.
// ReadMesh also refuses a coordinate outside the codec's range (CheckCoordinateRange, +-1e6);
// every reader refuses a file above kMaxMeshFileBytes before reading it.
Expected<Mesh> ReadMesh(const std::string& path, MeshCleanReport* report = nullptr);
Expected<Mesh> ReadObj(const std::string& path, MeshCleanReport* report = nullptr);
Expected<Mesh> ReadPly(const std::string& path, MeshCleanReport* report = nullptr);

// The same, from memory; `name` prefixes error messages (a path, or "" for none).
Expected<Mesh> DecodeObj(std::string_view text, const std::string& name,
                         MeshCleanReport* report = nullptr);
Expected<Mesh> DecodePly(const uint8_t* data, size_t size, const std::string& name,
                         MeshCleanReport* report = nullptr);

// In-memory encoders. OBJ: "v x y z" with 9 significant digits (round-trips every float
// exactly, independent of the C locale) and 1-based "f a b c". PLY: binary_little_endian,
// float x, y, z and a "list uchar int vertex_indices" face list. Decoding the output gives
// back the same mesh bit for bit (if the mesh was clean to start with).
std::string EncodeObj(const Mesh& mesh);
std::vector<uint8_t> EncodePly(const Mesh& mesh);

// Encodes by extension (.obj, or .ply = binary little endian; else kUsage) and writes through
// WriteFileAtomic (kIoError if `path` exists and !overwrite, or on a write failure).
// An invalid mesh (ValidateMesh fails) is refused with kInternal: it is a caller's bug.
// sync = false: no fsync (AtomicFile::Open), for a folder the caller syncs once.
Status WriteMesh(const std::string& path, const Mesh& mesh, bool overwrite, bool sync = true);

// True if `path` ends in .obj or .ply (case-insensitive): the files a sequence folder holds.
bool IsMeshFileName(const std::string& path);

}  // namespace edmc
