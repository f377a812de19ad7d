// Triangle meshes given by the scene (mesh2) or read from OBJ / PLY files through assimp. Both end in
// make_mesh, so a file is checked exactly like a mesh2 written in the scene. assimp 5.2's PLY reader hangs on a
// header without end_header and crashes on a truncated binary body, so PLY files are checked first (ply_check).
#include "lang/shapes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace thrifty::lang {
namespace {

ShapeResult failure(std::string message) {
  ShapeResult result;
  result.error = std::move(message);
  return result;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string vertex_count(std::size_t n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

/// The first face index outside [0, vertex_count), as a message.
std::optional<std::string> index_error(const std::vector<glm::ivec3>& faces, std::size_t count) {
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = faces[f][k];
      if (index < 0 || std::size_t(index) >= count) {
        return "face " + std::to_string(f) + " index " + std::to_string(index) + " is out of range (" +
               vertex_count(count) + ")";
      }
    }
  }
  return std::nullopt;
}

/// All triangle faces of the scene's meshes, with node transforms already applied by assimp.
void gather_triangles(const aiScene& scene, std::vector<glm::vec3>& vertices, std::vector<glm::ivec3>& faces) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      vertices.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Points and lines survive triangulation; they have no area to light.
      if (face.mNumIndices != 3) continue;
      faces.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2]));
    }
  }
}

}  // namespace

ShapeResult make_mesh(const std::vector<glm::vec3>& vertices, const std::vector<glm::ivec3>& faces) {
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (!finite(vertices[v])) return failure("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  if (faces.empty()) return failure("mesh has no faces");
  if (auto error = index_error(faces, vertices.size())) return failure(*error);
  ShapeResult result;
  result.triangles.positions = vertices;
  std::size_t dropped = 0, first_dropped = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const glm::ivec3 t = faces[f];
    if (is_degenerate_triangle(vertices[t.x], vertices[t.y], vertices[t.z])) {
      if (dropped++ == 0) first_dropped = f;
      continue;
    }
    result.triangles.indices.insert(result.triangles.indices.end(),
                                    {std::uint32_t(t.x), std::uint32_t(t.y), std::uint32_t(t.z)});
  }
  if (result.triangles.indices.empty()) return failure("mesh has no faces with non-zero area");
  if (dropped > 0) {
    result.warnings.push_back("dropped " + std::to_string(dropped) + " zero-area face" + (dropped == 1 ? "" : "s") +
                              " (first: face " + std::to_string(first_dropped) + ")");
  }
  return result;
}

namespace {

/// One PLY property: a scalar of `size` bytes, or a list (count of `count_size` bytes, then items of `size`).
struct PlyProperty {
  int size = 0;
  int count_size = 0;
};

struct PlyElement {
  std::string name;
  std::uint64_t rows = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  ///< ascii, binary_little_endian or binary_big_endian
  std::vector<PlyElement> elements;
  std::size_t body = 0;  ///< byte offset of the data after end_header
};

int ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32") return 4;
  if (type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

/// Reads one header line's words into the header; false if the line is not understood.
bool read_header_line(const std::vector<std::string>& words, PlyHeader& header) {
  if (words.empty() || words[0] == "comment" || words[0] == "obj_info") return true;
  if (words[0] == "format" && words.size() == 3) {
    header.format = words[1];
    return header.format == "ascii" || header.format == "binary_little_endian" ||
           header.format == "binary_big_endian";
  }
  const auto is_count = [](const std::string& w) {
    return !w.empty() && w.size() <= 18 && std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (words[0] == "element" && words.size() == 3 && is_count(words[2])) {
    header.elements.push_back({words[1], std::stoull(words[2]), {}});
    return true;
  }
  if (words[0] != "property" || header.elements.empty()) return false;
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list") property = {ply_type_size(words[3]), ply_type_size(words[2])};
  else if (words.size() == 3) property.size = ply_type_size(words[1]);
  if (property.size == 0 || (words[1] == "list" && property.count_size == 0)) return false;
  header.elements.back().properties.push_back(property);
  return true;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

/// Parses the header, or says what is wrong with it.
std::optional<std::string> read_ply_header(const std::string& bytes, PlyHeader& header) {
  std::size_t at = 0;
  for (int number = 1;; ++number) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) return "the PLY header has no end_header line";
    std::string line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    if (number == 1 && line != "ply") return "the file does not start with 'ply'";
    if (number == 1) continue;
    if (line == "end_header") break;
    if (!read_header_line(split_words(line), header)) {
      return "PLY header line " + std::to_string(number) + " is not understood: '" + line + "'";
    }
  }
  if (header.format.empty()) return "the PLY header has no format line";
  header.body = at;
  return std::nullopt;
}

/// Walks the ASCII body word by word; false if it ends before the header's rows do.
bool ascii_body_complete(const std::string& bytes, const PlyHeader& header, std::string& bad_element) {
  std::istringstream in(bytes.substr(header.body));
  std::string word;
  for (const PlyElement& element : header.elements) {
    bad_element = element.name;
    for (std::uint64_t row = 0; row < element.rows; ++row) {
      for (const PlyProperty& property : element.properties) {
        if (!(in >> word)) return false;
        if (property.count_size == 0) continue;
        char* end = nullptr;
        const long count = std::strtol(word.c_str(), &end, 10);
        if (*end != '\0' || count < 0) return false;
        for (long k = 0; k < count; ++k) {
          if (!(in >> word)) return false;
        }
      }
    }
  }
  return true;
}

/// Walks the binary body by sizes and list counts; false if it ends before the header's rows do.
bool binary_body_complete(const std::string& bytes, const PlyHeader& header, std::string& bad_element) {
  const bool big_endian = header.format == "binary_big_endian";
  std::size_t at = header.body;
  for (const PlyElement& element : header.elements) {
    bad_element = element.name;
    for (std::uint64_t row = 0; row < element.rows; ++row) {
      for (const PlyProperty& property : element.properties) {
        std::uint64_t count = 1;
        if (property.count_size > 0) {
          if (bytes.size() - at < std::size_t(property.count_size)) return false;
          count = 0;
          for (int b = 0; b < property.count_size; ++b) {
            const int index = big_endian ? b : property.count_size - 1 - b;
            count = (count << 8) | static_cast<unsigned char>(bytes[at + index]);
          }
          at += property.count_size;
        }
        if ((bytes.size() - at) / property.size < count) return false;
        at += count * property.size;
      }
    }
  }
  return true;
}

/// Why assimp must not be given this PLY file, if it must not.
std::optional<std::string> ply_check(const std::string& bytes) {
  PlyHeader header;
  if (auto error = read_ply_header(bytes, header)) return error;
  std::string element;
  const bool complete = header.format == "ascii" ? ascii_body_complete(bytes, header, element)
                                                 : binary_body_complete(bytes, header, element);
  if (!complete) return "the PLY data ends before all rows of element '" + element + "'";
  return std::nullopt;
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Why the file cannot be handed to assimp, if it cannot: wrong kind, a folder, or a malformed PLY file.
std::optional<std::string> precheck(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".ply") return "only .obj and .ply files are read";
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return "it is a directory";
  if (ext != ".ply") return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;  // assimp names the reason
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ply_check(bytes);
}

}  // namespace

ShapeResult load_mesh_file(const std::string& path) {
  if (auto reason = precheck(path)) return failure("cannot read mesh file '" + path + "': " + *reason);
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) return failure("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  std::vector<glm::vec3> vertices;
  std::vector<glm::ivec3> faces;
  gather_triangles(*scene, vertices, faces);
  if (faces.empty()) return failure("mesh file '" + path + "' has no triangles");
  ShapeResult result = make_mesh(vertices, faces);
  if (result.error) result.error = "mesh file '" + path + "': " + *result.error;
  for (std::string& warning : result.warnings) warning = "mesh file '" + path + "': " + warning;
  return result;
}

}  // namespace thrifty::lang
