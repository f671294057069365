#include "codec/export/gltf_export.h"

#include <cstring>
#include <sstream>
#include <string>

#include "codec/export/tinygltf.h"
#include "edmc/version.h"

namespace edmc {

namespace {

constexpr char kDracoExtension[] = "KHR_draco_mesh_compression";

int AddBufferView(tinygltf::Model& model, const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;  // 0: none (a Draco bitstream is no vertex or index data)
  buffer.insert(buffer.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);  // the next view starts 4-aligned, as accessors need
  model.bufferViews.push_back(view);
  return int(model.bufferViews.size() - 1);
}

// view -1: the data is in a Draco bitstream (the accessor only states count and bounds).
int AddAccessor(tinygltf::Model& model, int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return int(model.accessors.size() - 1);
}

void SetBounds(tinygltf::Accessor& a, const Aabb& box) {
  a.minValues = {box.min.x(), box.min.y(), box.min.z()};
  a.maxValues = {box.max.x(), box.max.y(), box.max.z()};
}

// POSITION and indices accessors with their data in buffer views.
void AddPlainPrimitive(tinygltf::Model& model, const Mesh& mesh, tinygltf::Primitive& p) {
  const int positions = AddBufferView(model, mesh.position_data(), mesh.vertex_count() * sizeof(Vec3),
                                      TINYGLTF_TARGET_ARRAY_BUFFER);
  const int indices = AddBufferView(model, mesh.faces.data(), mesh.face_count() * sizeof(Face),
                                    TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  p.attributes["POSITION"] =
      AddAccessor(model, positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.vertex_count());
  SetBounds(model.accessors.back(), BoundingBox(mesh));
  p.indices = AddAccessor(model, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3 * mesh.face_count());
}

// The Draco bitstream in a buffer view named by the extension; accessors without views.
Status AddDracoPrimitive(tinygltf::Model& model, const Mesh& mesh, const DracoExportSettings& settings,
                         tinygltf::Primitive& p) {
  EDMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> drc, EncodeDrc(mesh, settings));
  EDMC_ASSIGN_OR_RETURN(const DracoMeshFacts facts, ReadDracoFacts(drc));
  const int view = AddBufferView(model, drc.data(), drc.size(), 0);
  p.attributes["POSITION"] = AddAccessor(model, -1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, facts.vertices);
  SetBounds(model.accessors.back(), facts.box);
  p.indices = AddAccessor(model, -1, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3 * size_t(facts.faces));
  tinygltf::Value::Object attributes{{"POSITION", tinygltf::Value(int(facts.position_id))}};
  tinygltf::Value::Object extension{{"bufferView", tinygltf::Value(view)}, {"attributes", tinygltf::Value(attributes)}};
  p.extensions[kDracoExtension] = tinygltf::Value(extension);
  model.extensionsUsed.push_back(kDracoExtension);
  model.extensionsRequired.push_back(kDracoExtension);
  return Status::Ok();
}

}  // namespace

Expected<std::vector<uint8_t>> EncodeGlb(const Mesh& mesh, const GlbSettings& settings) {
  if (mesh.empty()) return BadInput("cannot write an empty mesh as glTF");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "edmc " EDMC_VERSION_STRING;
  model.buffers.resize(1);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  if (settings.draco) EDMC_RETURN_IF_ERROR(AddDracoPrimitive(model, mesh, settings.draco_settings, primitive));
  else AddPlainPrimitive(model, mesh, primitive);
  model.buffers[0].data.shrink_to_fit();
  tinygltf::Mesh m;
  m.primitives.push_back(primitive);
  model.meshes.push_back(m);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    return InternalError("tinygltf could not write the glTF binary");
  const std::string bytes = out.str();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace edmc
