#include "geometry/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "geometry/atomic_output.h"
#include "geometry/error.h"
#include "geometry/obj_scan.h"
#include "geometry/ply_io.h"

namespace meshinv {
namespace {

namespace fs = std::filesystem;

constexpr char kMaterialName[] = "meshinv_texture";

// OpenMesh's readers triangulate polygons when they read into a triangle mesh, but leave the
// corner UVs of all but the first triangle of each polygon unset (NaN seen on a quad OBJ). So
// files are read into a polygon mesh and fan-triangulated here, carrying the corner UVs.
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

// Fan-triangulates `poly` into `file.mesh`, counting the triangles the mesh refuses.
void triangulate(const PolyMesh& poly, MeshFile& file) {
  Mesh& mesh = file.mesh;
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
      if (!t.is_valid()) {
        ++file.non_manifold_triangles;
        continue;
      }
      for (const Mesh::HalfedgeHandle h : mesh.fh_range(t)) {
        for (const size_t c : fan) {
          if (mesh.to_vertex_handle(h) == corners[c]) mesh.set_texcoord2D(h, uvs[c]);
        }
      }
    }
  }
}

void require_wedge_uvs(const Mesh& mesh, const std::string& path) {
  if (!mesh.has_halfedge_texcoords2D()) {
    throw file_error(path, "cannot write a textured mesh without per-corner UVs");
  }
}

// `path` is the destination the user named; `temporary` the staged file written.
void write_obj(const std::string& temporary, const std::string& path, const std::string& mtl_name,
               const Mesh& mesh) {
  std::FILE* file = std::fopen(temporary.c_str(), "w");
  if (!file) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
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
  // A short write (a full disk) shows in the stream's error flag or in the final flush.
  const bool written = !std::ferror(file);
  if (std::fclose(file) != 0 || !written) {
    throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
  }
}

void write_mtl(const std::string& temporary, const std::string& path,
               const std::string& texture_name) {
  std::ofstream out(temporary);
  out << "newmtl " << kMaterialName << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd "
      << texture_name << "\n";
  out.close();
  if (!out) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
}

// OFF and STL files are read by OpenMesh without a scan of their own: their points are checked
// here (OBJ ones by scan_obj, PLY ones by read_ply).
void check_vertices(const Mesh& mesh, const std::string& path) {
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(v);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]) || std::abs(p[k]) > kMaxVertexCoordinate) {
        std::ostringstream value;
        value << p[k];
        throw file_error(path, "vertex " + std::to_string(v.idx()) + " has coordinate " +
                                   value.str() +
                                   "; coordinates must be finite numbers within ±1e18");
      }
    }
  }
}

}  // namespace

std::string dropped_faces_warning(const MeshFile& file, const std::string& path) {
  const int dropped = file.degenerate_triangles + file.non_manifold_triangles;
  if (dropped == 0) return "";
  std::string reasons;
  if (file.non_manifold_triangles > 0) {
    reasons = std::to_string(file.non_manifold_triangles) +
              " non-manifold (a third face on an edge, a duplicate face, or a vertex whose faces "
              "form no fan)";
  }
  if (file.degenerate_triangles > 0) {
    reasons += (reasons.empty() ? "" : ", ") + std::to_string(file.degenerate_triangles) +
               " degenerate (a corner repeated)";
  }
  return path + ": " + std::to_string(dropped) + " of the file's " +
         std::to_string(file.file_triangles) + " triangles were not kept: " + reasons;
}

void write_textured_mesh(StagedOutput& output, const std::string& path, const Mesh& mesh,
                         const Image& texture) {
  require_wedge_uvs(mesh, path);
  const fs::path target(path);
  const std::string extension = target.extension().string();
  if (extension != ".obj" && extension != ".ply") {
    throw file_error(path, "unsupported mesh format '" + extension + "' (use .obj or .ply)");
  }
  const std::string texture_name = target.stem().string() + ".png";
  const fs::path folder = target.parent_path();

  write_image(output, (folder / texture_name).string(), texture);
  if (extension == ".obj") {
    const std::string mtl_name = target.stem().string() + ".mtl";
    const std::string mtl_path = (folder / mtl_name).string();
    write_mtl(output.stage(mtl_path), mtl_path, texture_name);
    write_obj(output.stage(path), path, mtl_name, mesh);
  } else {
    write_ply(output.stage(path), path, mesh, texture_name);
  }
}

void write_textured_mesh(const std::string& path, const Mesh& mesh, const Image& texture) {
  StagedOutput output;
  write_textured_mesh(output, path, mesh, texture);
  output.commit();
}

MeshFile read_mesh(const std::string& path) {
  if (!fs::exists(path)) throw file_error(path, "no such file");
  if (fs::path(path).extension() == ".ply") {
    MeshFile file = read_ply(path);
    file.mesh.update_normals();
    return file;
  }
  const bool is_obj = fs::path(path).extension() == ".obj";
  const ObjScan scan = is_obj ? scan_obj(path) : ObjScan();
  PolyMesh poly;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::FaceTexCoord;
  if (!OpenMesh::IO::read_mesh(poly, path, options)) {
    throw file_error(path, "cannot read as a mesh (OBJ, PLY, OFF or STL)");
  }
  MeshFile file;
  triangulate(poly, file);
  if (is_obj) {
    // What OpenMesh's reader already dropped does not reach triangulate: count it from the scan.
    file.file_triangles = scan.triangles;
    const int refused = std::max(0, scan.triangles - int(file.mesh.n_faces()));
    file.degenerate_triangles = std::min(refused, scan.degenerate_triangles);
    file.non_manifold_triangles = refused - file.degenerate_triangles;
  } else {
    file.file_triangles = int(file.mesh.n_faces()) + file.non_manifold_triangles;
    check_vertices(file.mesh, path);
  }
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
