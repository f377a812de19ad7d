// mesh2 checks and OBJ / PLY loading through assimp, from small files written into a temporary folder.
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "tests/unit/lang/shapes/measure.h"

namespace thrifty::lang {
namespace {

using test::triangle_count;

/// A fresh folder per test under the system's temporary folder, removed afterwards.
class MeshFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = std::filesystem::temp_directory_path() / ("thrifty_shapes_" + std::string(info->name()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path folder_;
};

constexpr const char* kCubeObj = R"(# unit cube, quads counter-clockwise seen from outside
o cube
v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
f 1 5 7 3
f 2 4 8 6
f 1 2 6 5
f 3 7 8 4
f 1 3 4 2
f 5 6 8 7
)";

constexpr const char* kTetrahedronPly = R"(ply
format ascii 1.0
comment corner tetrahedron, faces counter-clockwise seen from outside
element vertex 4
property float x
property float y
property float z
element face 4
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
)";

/// The corner tetrahedron as a binary PLY file in the given byte order.
std::string binary_tetrahedron(bool big_endian) {
  std::string text = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                     " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](auto value) {
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof value);
    text.append(raw, sizeof value);
  };
  for (float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(c);
  for (auto face : {std::array{0, 2, 1}, std::array{0, 1, 3}, std::array{0, 3, 2}, std::array{1, 2, 3}}) {
    put(std::uint8_t{3});
    for (int index : face) put(std::int32_t(index));
  }
  return text;
}

TEST(Mesh2, KeepsFacesAndChecksEveryIndex) {
  // Expect in-range faces to pass through and the first out-of-range index to be named with the vertex count.
  const std::vector<glm::vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const ShapeResult ok = make_mesh(v, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  ASSERT_FALSE(ok.error) << *ok.error;
  EXPECT_EQ(triangle_count(ok.triangles), 4u);
  EXPECT_NEAR(test::enclosed_volume(ok.triangles), 1.0 / 6.0, 1e-7);
  std::vector<glm::vec3> nine(9, glm::vec3(0));
  const std::vector<glm::ivec3> faces = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 9, 1}};
  EXPECT_EQ(make_mesh(nine, faces).error, "face 3 index 9 is out of range (9 vertices)");
  EXPECT_EQ(make_mesh(v, {{0, 1, -1}}).error, "face 0 index -1 is out of range (4 vertices)");
}

TEST(Mesh2, ErrorTextsAndDroppedFaces) {
  // Expect non-finite vertices and empty meshes refused; zero-area faces dropped with a warning.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(make_mesh({{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, {{0, 1, 2}}).error, "vertex 1 has a non-finite coordinate");
  EXPECT_EQ(make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}).error, "mesh has no faces");
  const std::vector<glm::vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  EXPECT_EQ(make_mesh(v, {{0, 1, 3}}).error, "mesh has no faces with non-zero area");
  const ShapeResult r = make_mesh(v, {{0, 1, 2}, {0, 1, 3}, {1, 1, 2}});
  ASSERT_FALSE(r.error);
  EXPECT_EQ(triangle_count(r.triangles), 1u);
  EXPECT_EQ(r.warnings, std::vector<std::string>{"dropped 2 zero-area faces (first: face 1)"});
}

TEST_F(MeshFile, ObjQuadsAreTriangulatedIntoAClosedOutwardCube) {
  // Expect the six quads to become 12 triangles on 8 joined vertices, closed, facing out, volume 1, area 6.
  const ShapeResult r = load_mesh_file(write("cube.obj", kCubeObj));
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(triangle_count(r.triangles), 12u);
  EXPECT_EQ(r.triangles.positions.size(), 8u);
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_EQ(test::count_facing_inward(r.triangles, {0.5, 0.5, 0.5}), 0u);
  EXPECT_NEAR(test::enclosed_volume(r.triangles), 1.0, 1e-6);
  EXPECT_NEAR(test::area(r.triangles), 6.0, 1e-6);
}

TEST_F(MeshFile, AsciiPlyTetrahedron) {
  // Expect the corner tetrahedron to load as 4 outward triangles enclosing 1/6.
  const ShapeResult r = load_mesh_file(write("tetra.ply", kTetrahedronPly));
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(triangle_count(r.triangles), 4u);
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_NEAR(test::enclosed_volume(r.triangles), 1.0 / 6.0, 1e-7);
}

TEST_F(MeshFile, BinaryPlyInBothByteOrders) {
  // Expect the binary tetrahedron, little- and big-endian, to load as 4 outward triangles enclosing 1/6.
  for (bool big_endian : {false, true}) {
    const ShapeResult r = load_mesh_file(write("tetra.ply", binary_tetrahedron(big_endian)));
    ASSERT_FALSE(r.error) << *r.error;
    EXPECT_EQ(triangle_count(r.triangles), 4u);
    EXPECT_NEAR(test::enclosed_volume(r.triangles), 1.0 / 6.0, 1e-7) << big_endian;
  }
}

TEST_F(MeshFile, EveryTruncatedPlyIsRefusedNeverHangsOrCrashes) {
  // Expect every prefix of the binary and ASCII tetrahedra to give an error (assimp alone hangs or crashes on
  // some of them).
  for (const std::string& full : {binary_tetrahedron(false), std::string(kTetrahedronPly)}) {
    for (std::size_t length = 0; length + 1 < full.size(); length += 5) {
      EXPECT_TRUE(load_mesh_file(write("cut.ply", full.substr(0, length))).error) << length;
    }
    // And the cut just before the end, where only the last value is missing.
    EXPECT_TRUE(load_mesh_file(write("cut.ply", full.substr(0, full.size() - 2))).error);
  }
}

TEST_F(MeshFile, PlyFaceIndicesAndPositionsAreCheckedBeforeAssimp) {
  // Expect negative or too large PLY face indices, ASCII rows not on one line each (assimp reads by line), and a
  // vertex element without x, y, z, to be refused.
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  const std::string negative = write("negative.ply", head + "3 0 1 -5\n");
  EXPECT_EQ(load_mesh_file(negative).error,
            "cannot read mesh file '" + negative + "': PLY face 0 index -5 is out of range (3 vertices)");
  const std::string large = write("large.ply", head + "3 0 1 3\n");
  EXPECT_EQ(load_mesh_file(large).error,
            "cannot read mesh file '" + large + "': PLY face 0 index 3 is out of range (3 vertices)");
  const std::string split = write("split.ply", head.substr(0, head.size() - 6) + "0\n1 0\n3 0 1 2\n");
  EXPECT_EQ(load_mesh_file(split).error,
            "cannot read mesh file '" + split + "': PLY element 'vertex' row 2 has too few values");
  const std::string fraction = write("fraction.ply", head + "3 0 1 1.5\n");
  EXPECT_EQ(load_mesh_file(fraction).error,
            "cannot read mesh file '" + fraction + "': PLY face 0 index 1.5 is not a whole number");
  const std::string empty_face = write("empty_face.ply", head + "0\n");
  EXPECT_EQ(load_mesh_file(empty_face).error,
            "cannot read mesh file '" + empty_face + "': PLY face 0 has 0 corners; a face needs at least 3");
  const std::string extra = write("extra.ply", head + "3 0 1 2 7\n");
  EXPECT_EQ(load_mesh_file(extra).error,
            "cannot read mesh file '" + extra + "': PLY element 'face' row 0 has too many values");
  const std::string flat = write("flat.ply",
                                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                 "property float y\nend_header\n0 0\n");
  EXPECT_EQ(load_mesh_file(flat).error,
            "cannot read mesh file '" + flat + "': the PLY file has no vertex element with x, y and z");
}

TEST_F(MeshFile, KeepsTheFilesWindingAndMergesAllObjects) {
  // Expect a clockwise triangle to keep facing -z as written, and two objects in one file to be merged.
  const std::string text =
      "o first\nv 0 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\no second\nv 0 0 5\nv 1 0 5\nv 0 1 5\nf 4 5 6\n";
  const ShapeResult r = load_mesh_file(write("two.obj", text));
  ASSERT_FALSE(r.error) << *r.error;
  ASSERT_EQ(triangle_count(r.triangles), 2u);
  double z_first = 0.0, z_second = 0.0;
  for (std::size_t t = 0; t < 2; ++t) {
    const glm::dvec3 n = test::area_vector(r.triangles, t);
    (test::corner(r.triangles, t, 0).z < 1.0 ? z_first : z_second) = n.z;
  }
  EXPECT_LT(z_first, 0.0);
  EXPECT_GT(z_second, 0.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST_F(MeshFile, LinesAreSkippedWithAWarning) {
  // Expect an OBJ line element to be left out of the triangles and reported.
  const std::string path = write("line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\n");
  const ShapeResult r = load_mesh_file(path);
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(triangle_count(r.triangles), 1u);
  EXPECT_EQ(r.warnings, std::vector<std::string>{"mesh file '" + path + "': skipped 1 point or line primitives"});
}

TEST_F(MeshFile, MissingFileNamesThePathAndTheReason) {
  // Expect a missing file to be reported with its path and assimp's reason.
  const std::string path = (folder_ / "missing.obj").string();
  EXPECT_EQ(load_mesh_file(path).error, "cannot read mesh file '" + path + "': Unable to open file \"" + path + "\".");
}

TEST_F(MeshFile, MalformedFilesAreRefusedWithTheirCause) {
  // Expect bad indices, truncated or headless PLY data, folders and other formats to be refused, not to hang.
  const std::string obj = write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  EXPECT_EQ(load_mesh_file(obj).error, "cannot read mesh file '" + obj + "': OBJ: vertex index out of range");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n";
  const std::string headless = write("headless.ply", header);
  EXPECT_EQ(load_mesh_file(headless).error,
            "cannot read mesh file '" + headless + "': the PLY header has no end_header line");
  const std::string short_ply = write("short.ply", std::string(kTetrahedronPly).substr(0, 260));
  EXPECT_EQ(load_mesh_file(short_ply).error,
            "cannot read mesh file '" + short_ply + "': the PLY data ends early, at element 'face' row 1");
  const std::string binary = write("binary.ply",
                                   "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                   "property float y\nproperty float z\nend_header\n\x01\x02");
  EXPECT_EQ(load_mesh_file(binary).error,
            "cannot read mesh file '" + binary + "': PLY element 'vertex' has 3 rows of at least 12 bytes, more than "
            "the 2 bytes after the header hold");
  const std::string odd = write("odd.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n");
  EXPECT_EQ(load_mesh_file(odd).error,
            "cannot read mesh file '" + odd + "': PLY header line 4 is not understood: 'property half x'");
  const std::string empty = write("empty.obj", "# a comment and no geometry at all\n");
  EXPECT_EQ(load_mesh_file(empty).error, "mesh file '" + empty + "' has no triangles");
  std::filesystem::create_directories(folder_ / "folder.obj");
  const std::string folder = (folder_ / "folder.obj").string();
  EXPECT_EQ(load_mesh_file(folder).error, "cannot read mesh file '" + folder + "': it is a directory");
  EXPECT_EQ(load_mesh_file("x.stl").error, "cannot read mesh file 'x.stl': only .obj and .ply files are read");
}

TEST_F(MeshFile, PlyElementsAndPropertiesDeclaredTwiceAreRefused) {
  // Expect a second element or property of one name to be refused before assimp reads the file (its PLY reader
  // sizes its arrays by the first `element vertex` and fills them from both: heap corruption, found by fuzzing).
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string rows = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string twice = write("twice.ply", "ply\nformat ascii 1.0\n" + vertices + faces + vertices + faces +
                                                   "end_header\n" + rows + rows);
  EXPECT_EQ(load_mesh_file(twice).error, "cannot read mesh file '" + twice + "': PLY element 'vertex' is declared twice");
  const std::string property = write("property.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                     "property float x\nproperty float z\n" + faces + "end_header\n" + rows);
  EXPECT_EQ(load_mesh_file(property).error,
            "cannot read mesh file '" + property + "': PLY element 'vertex' has the property 'x' twice");
  // A carriage return inside a header line: assimp took "float\r" for another type and aborted the process.
  const std::string control = write("control.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                   "property float\r y\nproperty float z\n" + faces + "end_header\n" + rows);
  EXPECT_EQ(load_mesh_file(control).error,
            "cannot read mesh file '" + control + "': PLY header line 5 holds a control character");
}

TEST_F(MeshFile, PlyRowsThatCannotFitAreRefusedAtOnce) {
  // Expect an element without properties, and rows that cannot fit in the bytes after the header, to be refused
  // before any row is read (a 260-byte PLY with 999999999999999999 empty rows looped once per row).
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string empty = write("empty_rows.ply", "ply\nformat binary_little_endian 1.0\n" + vertices +
                                                        "element junk 999999999999999999\nend_header\n" +
                                                        std::string(36, '\0'));
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(load_mesh_file(empty).error,
            "cannot read mesh file '" + empty + "': PLY element 'junk' has 999999999999999999 rows but no properties");
  const std::string many = write("many_rows.ply", "ply\nformat binary_little_endian 1.0\n"
                                                  "element vertex 999999999999999999\nproperty float x\n"
                                                  "property float y\nproperty float z\nend_header\n" +
                                                      std::string(36, '\0'));
  EXPECT_EQ(load_mesh_file(many).error,
            "cannot read mesh file '" + many + "': PLY element 'vertex' has 999999999999999999 rows of at least 12 "
            "bytes, more than the 36 bytes after the header hold");
  const std::string ascii = write("ascii_rows.ply", "ply\nformat ascii 1.0\n" + vertices +
                                                        "element face 99999999\nproperty list uchar int vertex_indices\n"
                                                        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(load_mesh_file(ascii).error,
            "cannot read mesh file '" + ascii + "': PLY element 'face' has 99999999 rows of at least 2 bytes, more "
            "than the 26 bytes after the header hold");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
}

TEST_F(MeshFile, HugeObjPolygonsAreRefusedAtOnce) {
  // Expect an OBJ face of 10^5 corners (assimp took 2 minutes to triangulate it) to be refused before assimp, and
  // faces of up to 1024 corners to be read.
  std::string points = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::string face = "f";
  for (int i = 0; i < 100000; ++i) face += " " + std::to_string(1 + i % 3);
  const std::string huge = write("huge.obj", points + face + "\n");
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(load_mesh_file(huge).error,
            "cannot read mesh file '" + huge + "': OBJ face on line 4 has 100000 corners, more than 1024");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  std::string many;
  for (int f = 0; f < 200; ++f) {
    many += "f";
    for (int i = 0; i < 1000; ++i) many += " " + std::to_string(1 + i % 3);
    many += "\n";
  }
  const std::string total = write("total.obj", points + many);
  EXPECT_EQ(load_mesh_file(total).error,
            "cannot read mesh file '" + total + "': OBJ faces of more than 4 corners have more than 131072 corners in "
            "all (at line 135)");
  std::string ring;
  for (int i = 0; i < 1024; ++i)
    ring += "v " + std::to_string(std::cos(i * 2 * M_PI / 1024)) + " " + std::to_string(std::sin(i * 2 * M_PI / 1024)) +
            " 0\n";
  ring += "f";
  for (int i = 1; i <= 1024; ++i) ring += " " + std::to_string(i);
  const ShapeResult disc = load_mesh_file(write("disc.obj", ring + "\n"));
  ASSERT_FALSE(disc.error) << *disc.error;
  EXPECT_EQ(disc.triangles.indices.size() / 3, 1022u);
}

}  // namespace
}  // namespace thrifty::lang
