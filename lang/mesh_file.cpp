// Triangle meshes given by the scene (mesh2) or read from OBJ / PLY files through assimp. Both end in
// make_mesh, so a file is checked exactly like a mesh2 written in the scene. assimp 5.2's PLY reader hangs on a
// header without end_header or on a body shorter than its header says, and crashes on a truncated binary body,
// a negative face index or a face without corners, so every PLY value is walked first (ply_check) and only a
// sound file reaches assimp.
#include "lang/shapes.h"

#include "lang/scene/progress.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

#include <assimp/ProgressHandler.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

namespace thrifty::lang {
namespace {

/// Largest mesh file read (the PLY check holds it in memory whole).
constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 29;
/// assimp triangulates a face of n corners in about n^2 * 1.5e-8 s (10^5 corners: 2 minutes), so a face may have at
/// most kMaxFaceCorners corners, and the faces of more than 4 corners kMaxPolygonCorners in all (at most 2 s).
constexpr std::size_t kMaxFaceCorners = 1024;
constexpr std::size_t kMaxPolygonCorners = std::size_t(1) << 17;
/// Most triangles one mesh file may give (the scene's own budget, lang/evaluator.h).
constexpr std::uint64_t kMaxFileTriangles = std::uint64_t(1) << 24;

ShapeResult failure(std::string message) {
  ShapeResult result;
  result.error = std::move(message);
  return result;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string number(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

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

/// All triangle faces of the scene's meshes, with node transforms already applied by assimp; returns how many
/// point and line primitives were left out.
std::size_t gather_triangles(const aiScene& scene, std::vector<glm::vec3>& vertices, std::vector<glm::ivec3>& faces) {
  std::size_t skipped = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      vertices.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Points and lines survive triangulation; they have no area to light.
      if (face.mNumIndices != 3) {
        ++skipped;
        continue;
      }
      faces.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2]));
    }
  }
  return skipped;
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

/// One PLY property: a scalar of `type`, or a list of `type` items preceded by a count of `count_type`.
struct PlyProperty {
  std::string name;
  std::string type;
  std::string count_type;  ///< empty for a scalar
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

/// Size in bytes of a PLY scalar type; 0 if unknown.
int ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32") return 4;
  if (type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool is_count(const std::string& word) {
  return !word.empty() && word.size() <= 18 &&
         std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// Reads one header line's words into the header; false if the line is not understood.
bool read_header_line(const std::vector<std::string>& words, PlyHeader& header) {
  if (words.empty() || words[0] == "comment" || words[0] == "obj_info") return true;
  if (words[0] == "format" && words.size() == 3) {
    header.format = words[1];
    return header.format == "ascii" || header.format == "binary_little_endian" || header.format == "binary_big_endian";
  }
  if (words[0] == "element" && words.size() == 3 && is_count(words[2])) {
    header.elements.push_back({words[1], std::stoull(words[2]), {}});
    return true;
  }
  if (words[0] != "property" || header.elements.empty()) return false;
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list")
    property = {words[4], words[3], words[2]};
  else if (words.size() == 3)
    property = {words[2], words[1], ""};
  else
    return false;
  if (ply_type_size(property.type) == 0) return false;
  if (!property.count_type.empty() && ply_type_size(property.count_type) == 0) return false;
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
    // assimp 5.2 splits header words at spaces and tabs only: "float\r y" read as another type shifted every row,
    // and its triangulation then aborted the process (ai_assert, found by fuzz_mesh_file).
    if (std::any_of(line.begin(), line.end(), [](unsigned char c) { return c < 0x20 && c != '\t'; }))
      return "PLY header line " + std::to_string(number) + " holds a control character";
    if (!read_header_line(split_words(line), header)) {
      return "PLY header line " + std::to_string(number) + " is not understood: '" + line + "'";
    }
  }
  if (header.format.empty()) return "the PLY header has no format line";
  header.body = at;
  return std::nullopt;
}

/// The values of a PLY body one at a time, from ASCII words or binary scalars of either byte order.
class PlyValues {
 public:
  PlyValues(const std::string& bytes, const PlyHeader& header)
      : bytes_(bytes),
        at_(header.body),
        ascii_(header.format == "ascii"),
        swap_((header.format == "binary_big_endian") != (std::endian::native == std::endian::big)) {}

  /// The next value read as `type`; false when the data has run out or is not a number.
  /// In ASCII the value must be on the current row's line.
  bool next(const std::string& type, double& value) { return ascii_ ? next_word(value) : next_binary(type, value); }

  /// Ends a row: in ASCII, nothing but blanks may follow on its line (assimp reads one row per line).
  bool end_row() {
    if (!ascii_) return true;
    skip_blanks();
    if (at_ == bytes_.size()) return true;
    return bytes_[at_++] == '\n';
  }

  bool at_end() const { return at_ >= bytes_.size(); }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void skip_blanks() {
    while (at_ < bytes_.size() && is_blank(bytes_[at_])) ++at_;
  }

  bool next_word(double& value) {
    skip_blanks();
    const std::size_t begin = at_;
    while (at_ < bytes_.size() && !is_blank(bytes_[at_]) && bytes_[at_] != '\n') ++at_;
    if (begin == at_) return false;
    const std::string word = bytes_.substr(begin, at_ - begin);
    char* end = nullptr;
    value = std::strtod(word.c_str(), &end);
    return *end == '\0';
  }

  bool next_binary(const std::string& type, double& value) {
    const int size = ply_type_size(type);
    if (bytes_.size() - at_ < std::size_t(size)) {
      at_ = bytes_.size();  // a partial value is the end of the data
      return false;
    }
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, size);
    if (swap_) std::reverse(raw, raw + size);
    at_ += size;
    value = decode(type, raw);
    return true;
  }

  template <typename T>
  static double as(const unsigned char* raw) {
    T x;
    std::memcpy(&x, raw, sizeof x);
    return double(x);
  }

  static double decode(const std::string& t, const unsigned char* raw) {
    if (t == "char" || t == "int8") return as<std::int8_t>(raw);
    if (t == "uchar" || t == "uint8") return as<std::uint8_t>(raw);
    if (t == "short" || t == "int16") return as<std::int16_t>(raw);
    if (t == "ushort" || t == "uint16") return as<std::uint16_t>(raw);
    if (t == "int" || t == "int32") return as<std::int32_t>(raw);
    if (t == "uint" || t == "uint32") return as<std::uint32_t>(raw);
    if (t == "float" || t == "float32") return as<float>(raw);
    return as<double>(raw);
  }

  const std::string& bytes_;
  std::size_t at_;
  bool ascii_;
  bool swap_;
};

std::uint64_t vertex_rows(const PlyHeader& header) {
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") return element.rows;
  }
  return 0;
}

bool is_vertex_index_list(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && (property.name == "vertex_indices" || property.name == "vertex_index");
}

std::string ends_early(const PlyElement& element, std::uint64_t row) {
  return "the PLY data ends early, at element '" + element.name + "' row " + std::to_string(row);
}

/// Reads one row of `element`; says what is wrong with it, if anything.
std::optional<std::string> check_ply_row(PlyValues& values, const PlyElement& element, std::uint64_t row,
                                         std::uint64_t vertices) {
  const std::string bad_row = "PLY element '" + element.name + "' row " + std::to_string(row);
  for (const PlyProperty& property : element.properties) {
    double count = 1.0, value = 0.0;
    if (!property.count_type.empty() &&
        (!values.next(property.count_type, count) || count < 0.0 || count != std::floor(count))) {
      return values.at_end() ? ends_early(element, row) : bad_row + " has no valid list length";
    }
    // assimp's triangulation aborts the program on a face without corners.
    if (is_vertex_index_list(element, property) && count < 3) {
      return "PLY face " + std::to_string(row) + " has " + number(count) + " corners; a face needs at least 3";
    }
    for (double k = 0; k < count; ++k) {
      if (!values.next(property.type, value))
        return values.at_end() ? ends_early(element, row) : bad_row + " has too few values";
      if (!is_vertex_index_list(element, property)) continue;
      const std::string index = "PLY face " + std::to_string(row) + " index " + number(value);
      if (value != std::floor(value)) return index + " is not a whole number";
      if (!(value >= 0.0 && value < double(vertices))) return index + " is out of range (" + vertex_count(vertices) + ")";
    }
  }
  if (!values.end_row()) return bad_row + " has too many values";
  return std::nullopt;
}

/// The fewest bytes a row of `element` can take: each scalar's size and each list's count in binary, one character
/// per value and a separator in ASCII.
std::uint64_t min_row_bytes(const PlyElement& element, bool ascii) {
  std::uint64_t bytes = 0;
  for (const PlyProperty& p : element.properties)
    bytes += ascii ? 2 : std::uint64_t(ply_type_size(p.count_type.empty() ? p.type : p.count_type));
  return bytes;
}

/// Refuses, before reading any row, an element without properties (its rows would take no bytes) and elements
/// whose rows cannot fit in the bytes after the header (a count of 10^18 would otherwise be walked row by row).
std::optional<std::string> check_ply_sizes(const std::string& bytes, const PlyHeader& header) {
  const std::uint64_t available = bytes.size() - header.body;
  // One byte of slack: the last ASCII row needs no line end.
  std::uint64_t left = available + 1;
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    const PlyElement& element = header.elements[i];
    // assimp 5.2 sizes its arrays by the first element of a name and fills them from every one: a second
    // `element vertex` or `element face` wrote past them (found by fuzz_mesh_file under valgrind).
    for (std::size_t j = 0; j < i; ++j)
      if (header.elements[j].name == element.name) return "PLY element '" + element.name + "' is declared twice";
    for (std::size_t p = 0; p < element.properties.size(); ++p)
      for (std::size_t q = 0; q < p; ++q)
        if (element.properties[q].name == element.properties[p].name)
          return "PLY element '" + element.name + "' has the property '" + element.properties[p].name + "' twice";
    if (element.rows == 0) continue;
    if (element.properties.empty())
      return "PLY element '" + element.name + "' has " + std::to_string(element.rows) + " rows but no properties";
    const std::uint64_t row = min_row_bytes(element, header.format == "ascii");
    if (element.rows > left / row) {
      return "PLY element '" + element.name + "' has " + std::to_string(element.rows) + " rows of at least " +
             std::to_string(row) + " bytes, more than the " + std::to_string(available) +
             " bytes after the header hold";
    }
    left -= element.rows * row;
  }
  return std::nullopt;
}

/// Walks every value the header promises; says where the data ends early or does not fit the header.
std::optional<std::string> check_ply_body(const std::string& bytes, const PlyHeader& header,
                                          const scene::Progress* progress) {
  if (auto error = check_ply_sizes(bytes, header)) return error;
  PlyValues values(bytes, header);
  const std::uint64_t vertices = vertex_rows(header);
  for (const PlyElement& element : header.elements) {
    for (std::uint64_t row = 0; row < element.rows; ++row) {
      if (row % 65536 == 0 && progress && progress->cancelled()) return "interrupted";
      if (values.at_end()) return ends_early(element, row);
      if (auto error = check_ply_row(values, element, row, vertices)) return error;
    }
  }
  return std::nullopt;
}

/// True when the header's vertex element has x, y and z properties.
bool has_positions(const PlyHeader& header) {
  for (const PlyElement& element : header.elements) {
    if (element.name != "vertex") continue;
    int found = 0;
    for (const PlyProperty& p : element.properties)
      found += p.count_type.empty() && (p.name == "x" || p.name == "y" || p.name == "z");
    return found == 3;
  }
  return false;
}

/// Why assimp must not be given this PLY file, if it must not.
std::optional<std::string> ply_check(const std::string& bytes, const scene::Progress* progress) {
  PlyHeader header;
  if (auto error = read_ply_header(bytes, header)) return error;
  if (!has_positions(header)) return "the PLY file has no vertex element with x, y and z";
  return check_ply_body(bytes, header, progress);
}

/// The corners of an OBJ face line ("f 1 2 3 ..."), or 0 for another line.
std::size_t face_corners(std::string_view line) {
  if (line.size() < 2 || line[0] != 'f' || (line[1] != ' ' && line[1] != '\t')) return 0;
  std::size_t corners = 0;
  bool in_word = false;
  for (char c : line.substr(1)) {
    const bool blank = c == ' ' || c == '\t' || c == '\r' || c == '\\';
    corners += !blank && !in_word;
    in_word = !blank;
  }
  return corners;
}

/// Refuses an OBJ file whose faces would take assimp minutes to triangulate or give too many triangles.
std::optional<std::string> obj_check(const std::string& bytes, const scene::Progress* progress) {
  std::size_t polygon_corners = 0;
  std::uint64_t triangles = 0;
  std::size_t number = 0;
  for (std::size_t at = 0; at < bytes.size(); ++number) {
    if (number % 65536 == 0 && progress && progress->cancelled()) return "interrupted";
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) end = bytes.size();
    // A line ending in a backslash goes on in the next one.
    while (end < bytes.size() && end > at && bytes[end - 1 - (end >= 2 && bytes[end - 1] == '\r')] == '\\') {
      const std::size_t next = bytes.find('\n', end + 1);
      end = next == std::string::npos ? bytes.size() : next;
    }
    const std::size_t corners = face_corners(std::string_view(bytes).substr(at, end - at));
    const std::size_t line = number + 1;
    at = end + 1;
    if (corners > kMaxFaceCorners)
      return "OBJ face on line " + std::to_string(line) + " has " + std::to_string(corners) + " corners, more than " +
             std::to_string(kMaxFaceCorners);
    if (corners > 4 && (polygon_corners += corners) > kMaxPolygonCorners)
      return "OBJ faces of more than 4 corners have more than " + std::to_string(kMaxPolygonCorners) +
             " corners in all (at line " + std::to_string(line) + ")";
    if (corners >= 3 && (triangles += corners - 2) > kMaxFileTriangles)
      return "OBJ faces give more than " + std::to_string(kMaxFileTriangles) + " triangles (at line " +
             std::to_string(line) + ")";
  }
  return std::nullopt;
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Why the file cannot be handed to assimp, if it cannot: wrong kind, a folder or device, too large, a malformed
/// PLY file, or OBJ faces too large to triangulate.
std::optional<std::string> precheck(const std::string& path, const scene::Progress* progress) {
  const std::string ext = lowercase_extension(path);
  if (ext != ".obj" && ext != ".ply") return "only .obj and .ply files are read";
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) return "it is a directory";
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) return "it is not a regular file";
  if (const auto size = std::filesystem::file_size(path, error); !error && size > kMaxMeshFileBytes)
    return "it is larger than " + std::to_string(kMaxMeshFileBytes) + " bytes, the most thrifty reads";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;  // assimp names the reason
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ext == ".ply" ? ply_check(bytes, progress) : obj_check(bytes, progress);
}

/// Lets Ctrl-C stop assimp between the steps of its import.
class CancelAssimp : public Assimp::ProgressHandler {
 public:
  explicit CancelAssimp(const scene::Progress* progress) : progress_(progress) {}
  bool Update(float) override { return !(progress_ && progress_->cancelled()); }

 private:
  const scene::Progress* progress_;
};

}  // namespace

ShapeResult load_mesh_file(const std::string& path, const scene::Progress* progress) {
  if (auto reason = precheck(path, progress)) return failure("cannot read mesh file '" + path + "': " + *reason);
  Assimp::Importer importer;
  importer.SetProgressHandler(new CancelAssimp(progress));  // the importer owns and deletes it
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) return failure("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  std::vector<glm::vec3> vertices;
  std::vector<glm::ivec3> faces;
  const std::size_t skipped = gather_triangles(*scene, vertices, faces);
  if (faces.empty()) return failure("mesh file '" + path + "' has no triangles");
  ShapeResult result = make_mesh(vertices, faces);
  if (skipped > 0) result.warnings.push_back("skipped " + std::to_string(skipped) + " point or line primitives");
  if (result.error) result.error = "mesh file '" + path + "': " + *result.error;
  for (std::string& warning : result.warnings) warning = "mesh file '" + path + "': " + warning;
  return result;
}

}  // namespace thrifty::lang
