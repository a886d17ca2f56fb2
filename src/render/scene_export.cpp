#include "render/scene_export.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace animconv::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File openForWriting(const std::filesystem::path& path) {
  File f(std::fopen(path.string().c_str(), "w"));
  if (!f) throw Error("cannot write " + path.string());
  return f;
}

nlohmann::json vec(glm::vec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

}  // namespace

void writeSceneObj(const RenderScene& scene, const std::filesystem::path& stem) {
  const auto objPath = std::filesystem::path(stem).replace_extension(".obj");
  const auto mtlPath = std::filesystem::path(stem).replace_extension(".mtl");
  File obj = openForWriting(objPath), mtl = openForWriting(mtlPath);
  std::fprintf(obj.get(), "mtllib %s\n", mtlPath.filename().string().c_str());
  size_t base = 1, index = 0;
  scene.forEachWorldMesh([&](const Mesh& mesh, const std::vector<glm::vec3>& positions,
                             const std::vector<glm::vec3>& normals, bool figure) {
    // One material per mesh: names repeat across figures, their albedo does not always.
    const std::string name = mesh.material.name + "_" + std::to_string(index++);
    const Material& m = mesh.material;
    std::fprintf(mtl.get(), "newmtl %s\nKd %.6f %.6f %.6f\nKs %.6f %.6f %.6f\nNs %.3f\n\n", name.c_str(), m.albedo.x,
                 m.albedo.y, m.albedo.z, m.specular, m.specular, m.specular, m.shininess);
    std::fprintf(obj.get(), "o %s%s\nusemtl %s\n", figure ? "figure_" : "set_", name.c_str(), name.c_str());
    for (const glm::vec3& p : positions) std::fprintf(obj.get(), "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
    for (const glm::vec3& n : normals) std::fprintf(obj.get(), "vn %.5f %.5f %.5f\n", n.x, n.y, n.z);
    const bool hasNormals = normals.size() == positions.size();
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const size_t a = base + mesh.indices[t], b = base + mesh.indices[t + 1], c = base + mesh.indices[t + 2];
      if (hasNormals)
        std::fprintf(obj.get(), "f %zu//%zu %zu//%zu %zu//%zu\n", a, a, b, b, c, c);
      else
        std::fprintf(obj.get(), "f %zu %zu %zu\n", a, b, c);
    }
    base += positions.size();
  });
  if (std::ferror(obj.get()) || std::ferror(mtl.get())) throw Error("cannot write " + objPath.string());
}

void writeCameraAndLights(const CameraRig& camera, const LightRig& rig, const std::filesystem::path& path) {
  nlohmann::json j;
  j["camera"] = {{"eye", vec(camera.eye)},
                 {"forward", vec(camera.forward)},
                 {"up", vec(camera.up)},
                 {"verticalFovDegrees", 2.0 * std::atan(camera.tanHalfFov) * 180.0 / M_PI},
                 {"aspect", camera.aspect}};
  j["ambient"] = vec(rig.ambient);
  j["lights"] = nlohmann::json::array();
  for (const RenderLight& l : rig.lights)
    j["lights"].push_back({{"position", vec(l.position)},
                           {"intensity", vec(l.irradiance * l.referenceDistance2)},
                           {"radius", l.radius},
                           {"castsShadow", l.castsShadow},
                           {"figuresOnly", l.figuresOnly}});
  File f = openForWriting(path);
  const std::string text = j.dump(2) + "\n";
  if (std::fwrite(text.data(), 1, text.size(), f.get()) != text.size()) throw Error("cannot write " + path.string());
}

}  // namespace animconv::render
