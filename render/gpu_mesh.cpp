// GpuMesh: one mesh's vertex streams and index buffer (see mesh_renderer.h), plus validation
// of the plain arrays and vertex normals computed on upload.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "render/gl.h"
#include "render/mesh_renderer.h"

namespace edmc::render {
namespace {

// Keeps index counts within GLsizei and buffer sizes sane; far above any capture (~100k vertices).
constexpr std::size_t kMaxElements = std::size_t(1) << 26;

bool AllFinite(const float* v, std::size_t n, std::size_t* bad) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) {
      *bad = i;
      return false;
    }
  return true;
}

}  // namespace

Status ValidateMeshArrays(const MeshArrays& m) {
  if (m.vertex_count > kMaxElements || m.triangle_count > kMaxElements)
    return Error{"mesh: " + std::to_string(m.vertex_count) + " vertices / " + std::to_string(m.triangle_count) +
                 " triangles exceed the renderer's limit of 2^26"};
  if (m.vertex_count > 0 && m.positions == nullptr) return Error{"mesh: positions is null for " + std::to_string(m.vertex_count) + " vertices"};
  if (m.triangle_count > 0 && m.indices == nullptr) return Error{"mesh: indices is null for " + std::to_string(m.triangle_count) + " triangles"};
  std::size_t bad = 0;
  if (m.vertex_count > 0 && !AllFinite(m.positions, 3 * m.vertex_count, &bad))
    return Error{"mesh: position of vertex " + std::to_string(bad / 3) + " is not finite"};
  if (m.normals != nullptr && !AllFinite(m.normals, 3 * m.vertex_count, &bad))
    return Error{"mesh: normal of vertex " + std::to_string(bad / 3) + " is not finite"};
  for (std::size_t i = 0; i < 3 * m.triangle_count; ++i)
    if (m.indices[i] >= m.vertex_count)
      return Error{"mesh: triangle " + std::to_string(i / 3) + " uses vertex " + std::to_string(m.indices[i]) +
                   ", but there are only " + std::to_string(m.vertex_count) + " vertices"};
  return Status::Ok();
}

std::vector<float> ComputeVertexNormals(const float* positions, std::size_t vertex_count, const uint32_t* indices,
                                        std::size_t triangle_count) {
  std::vector<glm::vec3> sum(vertex_count, glm::vec3(0.0f));
  auto at = [&](uint32_t i) { return glm::vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]); };
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    // The cross product's length is twice the area: larger faces weigh more.
    const glm::vec3 n = glm::cross(at(b) - at(a), at(c) - at(a));
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  std::vector<float> out(3 * vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const float len = glm::length(sum[i]);
    const glm::vec3 n = len > 0.0f && std::isfinite(len) ? sum[i] / len : glm::vec3(0, 0, 1);
    out[3 * i] = n.x;
    out[3 * i + 1] = n.y;
    out[3 * i + 2] = n.z;
  }
  return out;
}

GpuMesh::GpuMesh(GpuMesh&& other) noexcept { *this = std::move(other); }

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
  if (this != &other) {
    Release();
    vao_ = std::exchange(other.vao_, 0);
    index_buffer_ = std::exchange(other.index_buffer_, 0);
    for (int s = 0; s < kStreamCount; ++s) {
      buffers_[s] = std::exchange(other.buffers_[s], 0);
      has_[s] = std::exchange(other.has_[s], false);
    }
    vertex_count_ = std::exchange(other.vertex_count_, 0);
    triangle_count_ = std::exchange(other.triangle_count_, 0);
    indices_ = std::move(other.indices_);
    bounds_min_ = other.bounds_min_;
    bounds_max_ = other.bounds_max_;
  }
  return *this;
}

GpuMesh::~GpuMesh() { Release(); }

void GpuMesh::Release() {
  if (vao_ == 0) return;
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &index_buffer_);
  glDeleteBuffers(kStreamCount, buffers_);
  vao_ = index_buffer_ = 0;
  std::fill(std::begin(buffers_), std::end(buffers_), 0u);
}

// The VAO records, per stream, its buffer and layout once; which streams are enabled changes
// with the data supplied.
void GpuMesh::EnsureObjects() {
  if (vao_ != 0) return;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &index_buffer_);
  glGenBuffers(kStreamCount, buffers_);
  glBindVertexArray(vao_);
  struct Layout {
    int size;
    GLenum type;
    bool integer;
  };
  const Layout layouts[kStreamCount] = {{3, GL_FLOAT, false}, {3, GL_FLOAT, false}, {1, GL_FLOAT, false},
                                        {3, GL_FLOAT, false}, {1, GL_UNSIGNED_BYTE, false}, {1, GL_INT, true}};
  for (int s = 0; s < kStreamCount; ++s) {
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[s]);
    if (layouts[s].integer)
      glVertexAttribIPointer(s, layouts[s].size, layouts[s].type, 0, nullptr);
    else  // mask bytes are not normalised: any non-zero byte is > 0.5 in the shader
      glVertexAttribPointer(s, layouts[s].size, layouts[s].type, GL_FALSE, 0, nullptr);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);  // element binding is VAO state
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::StoreStream(Stream s, const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffers_[s]);
  // Re-specifying the whole store lets the driver hand out fresh memory instead of waiting for
  // draws that still read the old positions.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, s <= kNormal ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(vao_);
  glEnableVertexAttribArray(s);
  glBindVertexArray(0);
  has_[s] = true;
}

void GpuMesh::UpdateBounds(const float* p) {
  bounds_min_ = bounds_max_ = vertex_count_ ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(0.0f);
  for (std::size_t i = 1; i < vertex_count_; ++i) {
    const glm::vec3 v(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    bounds_min_ = glm::min(bounds_min_, v);
    bounds_max_ = glm::max(bounds_max_, v);
  }
}

Status GpuMesh::Upload(const MeshArrays& mesh) {
  Status valid = ValidateMeshArrays(mesh);
  if (!valid) return valid;
  EnsureObjects();
  vertex_count_ = mesh.vertex_count;
  triangle_count_ = mesh.triangle_count;
  indices_.assign(mesh.indices, mesh.indices + 3 * mesh.triangle_count);
  glBindVertexArray(vao_);
  for (int s = kScalar; s < kStreamCount; ++s) {
    glDisableVertexAttribArray(s);
    has_[s] = false;
  }
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices_.size() * sizeof(uint32_t)), indices_.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  UpdateBounds(mesh.positions);
  StoreStream(kPosition, mesh.positions, 3 * vertex_count_ * sizeof(float));
  if (mesh.normals != nullptr) {
    StoreStream(kNormal, mesh.normals, 3 * vertex_count_ * sizeof(float));
  } else {
    const std::vector<float> n = ComputeVertexNormals(mesh.positions, vertex_count_, indices_.data(), triangle_count_);
    StoreStream(kNormal, n.data(), n.size() * sizeof(float));
  }
  return Status::Ok();
}

Status GpuMesh::CheckCount(const void* data, std::size_t count, const char* what) const {
  if (vao_ == 0) return Error{std::string(what) + ": no mesh uploaded yet"};
  if (data == nullptr) return Error{std::string(what) + ": data is null"};
  if (count != vertex_count_)
    return Error{std::string(what) + ": " + std::to_string(count) + " values for a mesh of " +
                 std::to_string(vertex_count_) + " vertices"};
  return Status::Ok();
}

Status GpuMesh::UpdatePositions(const float* positions, std::size_t vertex_count, const float* normals) {
  Status st = CheckCount(positions, vertex_count, "UpdatePositions");
  if (!st) return Error{st.error() + " (a new topology needs Upload)"};
  std::size_t bad = 0;
  if (!AllFinite(positions, 3 * vertex_count, &bad))
    return Error{"UpdatePositions: position of vertex " + std::to_string(bad / 3) + " is not finite"};
  if (normals != nullptr && !AllFinite(normals, 3 * vertex_count, &bad))
    return Error{"UpdatePositions: normal of vertex " + std::to_string(bad / 3) + " is not finite"};
  UpdateBounds(positions);
  StoreStream(kPosition, positions, 3 * vertex_count * sizeof(float));
  if (normals != nullptr) {
    StoreStream(kNormal, normals, 3 * vertex_count * sizeof(float));
  } else {
    const std::vector<float> n = ComputeVertexNormals(positions, vertex_count, indices_.data(), triangle_count_);
    StoreStream(kNormal, n.data(), n.size() * sizeof(float));
  }
  return Status::Ok();
}

Status GpuMesh::SetScalars(const float* scalars, std::size_t count) {
  Status st = CheckCount(scalars, count, "SetScalars");
  if (st) StoreStream(kScalar, scalars, count * sizeof(float));
  return st;
}

Status GpuMesh::SetTints(const float* rgb, std::size_t count) {
  Status st = CheckCount(rgb, count, "SetTints");
  if (st) StoreStream(kTint, rgb, 3 * count * sizeof(float));
  return st;
}

Status GpuMesh::SetHighlightMask(const uint8_t* mask, std::size_t count) {
  Status st = CheckCount(mask, count, "SetHighlightMask");
  if (st) StoreStream(kMask, mask, count);
  return st;
}

Status GpuMesh::SetRegions(const int32_t* region_ids, std::size_t count) {
  Status st = CheckCount(region_ids, count, "SetRegions");
  if (st) StoreStream(kRegion, region_ids, count * sizeof(int32_t));
  return st;
}

}  // namespace edmc::render
