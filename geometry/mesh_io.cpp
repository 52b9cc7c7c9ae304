#include "geometry/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/ply_io.h"

namespace meshinv {
namespace {

namespace fs = std::filesystem;

constexpr char kMaterialName[] = "meshinv_texture";

// OpenMesh's readers triangulate polygons when they read into a triangle mesh, but leave the
// corner UVs of all but the first triangle of each polygon unset (NaN seen on a quad OBJ). So
// files are read into a polygon mesh and fan-triangulated here, carrying the corner UVs.
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

Mesh triangulate(const PolyMesh& poly) {
  Mesh mesh;
  for (const PolyMesh::VertexHandle v : poly.vertices()) mesh.add_vertex(poly.point(v));
  for (const PolyMesh::FaceHandle f : poly.faces()) {
    std::vector<Mesh::VertexHandle> corners;
    std::vector<Mesh::TexCoord2D> uvs;
    for (const PolyMesh::HalfedgeHandle h : poly.fh_range(f)) {
      corners.push_back(Mesh::VertexHandle(poly.to_vertex_handle(h).idx()));
      uvs.push_back(poly.texcoord2D(h));
    }
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      const size_t fan[3] = {0, k, k + 1};
      const Mesh::FaceHandle t = mesh.add_face(corners[0], corners[k], corners[k + 1]);
      if (!t.is_valid()) continue;
      for (const Mesh::HalfedgeHandle h : mesh.fh_range(t)) {
        for (const size_t c : fan) {
          if (mesh.to_vertex_handle(h) == corners[c]) mesh.set_texcoord2D(h, uvs[c]);
        }
      }
    }
  }
  return mesh;
}

void require_wedge_uvs(const Mesh& mesh, const std::string& path) {
  if (!mesh.has_halfedge_texcoords2D()) {
    throw file_error(path, "cannot write a textured mesh without per-corner UVs");
  }
}

void write_obj(const std::string& temporary, const std::string& mtl_name, const Mesh& mesh) {
  std::FILE* file = std::fopen(temporary.c_str(), "w");
  if (!file) throw file_error(temporary, "cannot open for writing");
  std::fprintf(file, "# meshinv: %zu vertices, %zu faces\nmtllib %s\n", mesh.n_vertices(),
               mesh.n_faces(), mtl_name.c_str());
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    std::fprintf(file, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  std::map<std::pair<float, float>, int> uv_index;
  std::vector<int> corner_uv;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const Mesh::TexCoord2D& t = mesh.texcoord2D(h);
      const auto [it, inserted] =
          uv_index.emplace(std::make_pair(t[0], t[1]), int(uv_index.size()));
      if (inserted) std::fprintf(file, "vt %.9g %.9g\n", t[0], t[1]);
      corner_uv.push_back(it->second);
    }
  }
  std::fprintf(file, "usemtl %s\n", kMaterialName);
  size_t corner = 0;
  for (const Mesh::FaceHandle f : mesh.faces()) {
    std::fputc('f', file);
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      std::fprintf(file, " %d/%d", mesh.to_vertex_handle(h).idx() + 1, corner_uv[corner++] + 1);
    }
    std::fputc('\n', file);
  }
  if (std::fclose(file) != 0) throw file_error(temporary, "cannot write");
}

void write_mtl(const std::string& temporary, const std::string& texture_name) {
  std::ofstream out(temporary);
  out << "newmtl " << kMaterialName << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd "
      << texture_name << "\n";
  if (!out) throw file_error(temporary, "cannot write");
}

}  // namespace

void write_textured_mesh(const std::string& path, const Mesh& mesh, const Image& texture) {
  require_wedge_uvs(mesh, path);
  const fs::path target(path);
  const std::string extension = target.extension().string();
  if (extension != ".obj" && extension != ".ply") {
    throw file_error(path, "unsupported mesh format '" + extension + "' (use .obj or .ply)");
  }
  const std::string texture_name = target.stem().string() + ".png";
  const fs::path folder = target.parent_path();

  StagedOutput output;
  const std::string texture_temporary = output.stage((folder / texture_name).string());
  write_image(texture_temporary, texture);
  if (extension == ".obj") {
    const std::string mtl_name = target.stem().string() + ".mtl";
    write_mtl(output.stage((folder / mtl_name).string()), texture_name);
    write_obj(output.stage(path), mtl_name, mesh);
  } else {
    write_ply(output.stage(path), mesh, texture_name);
  }
  output.commit();
}

MeshFile read_mesh(const std::string& path) {
  if (!fs::exists(path)) throw file_error(path, "no such file");
  if (fs::path(path).extension() == ".ply") {
    MeshFile file = read_ply(path);
    file.mesh.update_normals();
    return file;
  }
  PolyMesh poly;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::FaceTexCoord;
  if (!OpenMesh::IO::read_mesh(poly, path, options)) {
    throw file_error(path, "cannot read as a mesh (OBJ, PLY, OFF or STL)");
  }
  MeshFile file;
  file.mesh = triangulate(poly);
  if (file.mesh.n_faces() == 0) throw file_error(path, "mesh has no faces");
  file.has_wedge_uvs = options.check(OpenMesh::IO::Options::FaceTexCoord);
  OpenMesh::MPropHandleT<std::map<int, std::string>> texture_names;
  if (poly.get_property_handle(texture_names, "TextureMapping") &&
      !poly.property(texture_names).empty()) {
    file.texture_file = poly.property(texture_names).begin()->second;
  }
  file.mesh.update_normals();
  return file;
}

}  // namespace meshinv
