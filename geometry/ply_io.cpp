#include "geometry/ply_io.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "geometry/error.h"

namespace meshinv {
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

PlyType parse_type(const std::string& name, const std::string& path) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  throw file_error(path, "unknown PLY property type '" + name + "'");
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::uint8, value_type = PlyType::float32;
};

struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> properties;
};

// Reads one value, from text or little-endian binary, as double.
class ValueReader {
 public:
  ValueReader(std::ifstream& in, bool binary, const std::string& path)
      : in_(in), binary_(binary), path_(path) {}

  double read(PlyType type) {
    if (!binary_) {
      // Through strtod, so that "nan" and "inf" are read as such and refused as coordinates by
      // name rather than as malformed data.
      std::string word;
      if (!(in_ >> word)) throw file_error(path_, "truncated PLY data");
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0') {
        throw file_error(path_, "malformed PLY data: '" + word + "' is not a number");
      }
      return value;
    }
    unsigned char bytes[8];
    in_.read(reinterpret_cast<char*>(bytes), std::streamsize(type_size(type)));
    if (!in_) throw file_error(path_, "truncated PLY data");
    switch (type) {
      case PlyType::int8:
        return double(int8_t(bytes[0]));
      case PlyType::uint8:
        return double(bytes[0]);
      case PlyType::int16:
        return double(as<int16_t>(bytes));
      case PlyType::uint16:
        return double(as<uint16_t>(bytes));
      case PlyType::int32:
        return double(as<int32_t>(bytes));
      case PlyType::uint32:
        return double(as<uint32_t>(bytes));
      case PlyType::float32:
        return double(as<float>(bytes));
      case PlyType::float64:
        return as<double>(bytes);
    }
    return 0;
  }

 private:
  template <class T>
  static T as(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  std::ifstream& in_;
  bool binary_;
  const std::string& path_;
};

template <class T>
void put(std::ofstream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

void check_coordinates(const double xyz[3], size_t vertex, const std::string& path) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(xyz[k]) || std::abs(xyz[k]) > kMaxVertexCoordinate) {
      std::ostringstream value;
      value << xyz[k];
      throw file_error(path, "vertex " + std::to_string(vertex) + " has coordinate " + value.str() +
                                 "; coordinates must be finite numbers within ±1e18");
    }
  }
}

}  // namespace

MeshFile read_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot open");
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw file_error(path, "not a PLY file");

  MeshFile result;
  bool binary = false;
  std::vector<Element> elements;
  while (true) {
    if (!std::getline(in, line)) throw file_error(path, "truncated PLY header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format == "binary_little_endian")
        binary = true;
      else if (format != "ascii")
        throw file_error(path, "unsupported PLY format '" + format + "'");
    } else if (keyword == "comment") {
      std::string tag;
      words >> tag;
      if (tag == "TextureFile") words >> result.texture_file;
    } else if (keyword == "element") {
      Element element;
      words >> element.name >> element.count;
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) throw file_error(path, "PLY property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, value_type;
        words >> count_type >> value_type;
        property.is_list = true;
        property.count_type = parse_type(count_type, path);
        property.value_type = parse_type(value_type, path);
      } else {
        property.value_type = parse_type(type, path);
      }
      words >> property.name;
      elements.back().properties.push_back(property);
    }
  }

  ValueReader reader(in, binary, path);
  Mesh& mesh = result.mesh;
  bool has_positions = false, has_faces = false;
  std::vector<Mesh::VertexHandle> vertices;
  for (const Element& element : elements) {
    const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    int x_index = -1, y_index = -1, z_index = -1;
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const std::string& name = element.properties[p].name;
      if (name == "x") x_index = int(p);
      if (name == "y") y_index = int(p);
      if (name == "z") z_index = int(p);
    }
    if (is_vertex) has_positions = x_index >= 0 && y_index >= 0 && z_index >= 0;
    for (size_t i = 0; i < element.count; ++i) {
      double xyz[3] = {0, 0, 0};
      std::vector<int> indices;
      std::vector<float> texcoords;
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          const double value = reader.read(property.value_type);
          if (int(p) == x_index) xyz[0] = value;
          if (int(p) == y_index) xyz[1] = value;
          if (int(p) == z_index) xyz[2] = value;
          continue;
        }
        const size_t count = size_t(reader.read(property.count_type));
        for (size_t k = 0; k < count; ++k) {
          const double value = reader.read(property.value_type);
          if (property.name == "vertex_indices" || property.name == "vertex_index") {
            indices.push_back(int(value));
          } else if (property.name == "texcoord") {
            texcoords.push_back(float(value));
          }
        }
      }
      if (is_vertex) {
        check_coordinates(xyz, vertices.size(), path);
        vertices.push_back(
            mesh.add_vertex(Mesh::Point(float(xyz[0]), float(xyz[1]), float(xyz[2]))));
      } else if (is_face) {
        has_faces = true;
        if (indices.size() < 3) continue;
        const bool face_has_uvs = texcoords.size() == 2 * indices.size();
        result.has_wedge_uvs = result.has_wedge_uvs || face_has_uvs;
        for (size_t k = 1; k + 1 < indices.size(); ++k) {
          const size_t corners[3] = {0, k, k + 1};
          std::vector<Mesh::VertexHandle> handles;
          for (const size_t c : corners) {
            if (indices[c] < 0 || size_t(indices[c]) >= vertices.size()) {
              throw file_error(path, "PLY face refers to vertex " + std::to_string(indices[c]) +
                                         " of " + std::to_string(vertices.size()));
            }
            handles.push_back(vertices[size_t(indices[c])]);
          }
          ++result.file_triangles;
          if (handles[0] == handles[1] || handles[1] == handles[2] || handles[0] == handles[2]) {
            ++result.degenerate_triangles;
            continue;
          }
          const Mesh::FaceHandle face = mesh.add_face(handles);
          if (!face.is_valid()) ++result.non_manifold_triangles;
          if (!face.is_valid() || !face_has_uvs) continue;
          for (const Mesh::HalfedgeHandle h : mesh.fh_range(face)) {
            for (const size_t c : corners) {
              if (mesh.to_vertex_handle(h) == vertices[size_t(indices[c])]) {
                mesh.set_texcoord2D(h, Mesh::TexCoord2D(texcoords[2 * c], texcoords[2 * c + 1]));
              }
            }
          }
        }
      }
    }
  }
  if (!has_positions) throw file_error(path, "PLY file has no vertex positions");
  if (!has_faces || mesh.n_faces() == 0) throw file_error(path, "PLY file has no faces");
  return result;
}

void write_ply(const std::string& temporary, const std::string& path, const Mesh& mesh,
               const std::string& texture_file) {
  std::ofstream out(temporary, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment TextureFile " << texture_file
      << "\nelement vertex " << mesh.n_vertices()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << mesh.n_faces()
      << "\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
         "end_header\n";
  for (const Mesh::VertexHandle v : mesh.vertices()) {
    for (int k = 0; k < 3; ++k) put<float>(out, mesh.point(v)[k]);
  }
  for (const Mesh::FaceHandle f : mesh.faces()) {
    const auto valence = static_cast<unsigned char>(mesh.valence(f));
    put<unsigned char>(out, valence);
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      put<int32_t>(out, mesh.to_vertex_handle(h).idx());
    }
    put<unsigned char>(out, static_cast<unsigned char>(2 * valence));
    for (const Mesh::HalfedgeHandle h : mesh.fh_range(f)) {
      put<float>(out, mesh.texcoord2D(h)[0]);
      put<float>(out, mesh.texcoord2D(h)[1]);
    }
  }
  out.close();  // the last flush is where a full disk shows
  if (!out) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
}

}  // namespace meshinv
