// The help texts of the command line (declared in options.h).
#include "gather/cli/options.h"

namespace thrifty::cli {
namespace {

constexpr std::string_view kGeneral =
    "usage: thrifty render FILE.scene [options]      render an image\n"
    "       thrifty solve FILE.scene [-o OUT.sol] [options]   solve the radiosity and write the solution file\n"
    "       thrifty export FILE.scene -o OUT.ply|OUT.glb [options]   the leaf mesh with its radiosity\n"
    "       thrifty check FILE.scene [options]       parse, validate, print a summary and the settings in force\n"
    "       thrifty compare A B [--diff OUT] [--scale S]   RMSE and CIELAB Delta E between two images\n"
    "       thrifty merge OUT PART...                stitch the part files of render --tile into one image\n"
    "       thrifty --help | --version | COMMAND --help\n"
    "exit status: 0 success, 1 internal failure, 2 bad input, 130 interrupted\n";

constexpr std::string_view kRender =
    "usage: thrifty render FILE.scene [options]\n"
    "  -o OUT               output image (.exr .hdr .pfm linear; .png .jpg with exposure and sRGB);\n"
    "                       default: the setting image.output\n"
    "  --variant NAME|all   render a variant of the scene (output gets -NAME before the extension),\n"
    "                       or the base and every variant in turn, then a comparison sheet\n"
    "                       (OUT-sheet.png, OUT-sheet.json)\n"
    "  --reference NAME     with --variant all: the render the others are compared with (a variant's\n"
    "                       name or base); default: the setting reference\n"
    "  -D Name=value        declare Name before the scene is read (value is an expression's text)\n"
    "  -I DIR               search DIR for included files\n"
    "  --set key=value      override a setting after the variant (thrifty check lists them)\n"
    "  --threads N          worker threads (0: every core)\n"
    "  --seed N             seed of every random choice\n"
    "  --mesh               also write OUT-mesh.png, the leaf mesh over the radiosity image\n"
    "  --samples-image      also write OUT-samples.exr (red: visibility, green: form-factor samples / N)\n"
    "  --camera NAME|all    render a named camera (output gets -NAME before the extension), or the\n"
    "                       unnamed camera and every named one, all from one solution\n"
    "  --frames N           render N animation frames, OUT-0000.ext ...; the scene is read per frame\n"
    "                       with clock from A to B; the radiosity is solved again only when it changes\n"
    "  --clock A:B          clock of the first and the last frame (default 0:1)\n"
    "  --frame-range A:B    with --frames: render only frames A to B (from 0), e.g. one chunk of a job array\n"
    "  --solution FILE      render from a solution file (thrifty solve) instead of solving; refused if it\n"
    "                       was solved from other geometry, materials or radiosity settings\n"
    "  --cache DIR          keep solutions in DIR by their hash and reuse them (the setting radiosity.cache)\n"
    "  --tile I/N           render only tile I of N (bands of rows, I from 0) into OUT.tile-I-of-N.part;\n"
    "                       thrifty merge stitches the parts\n"
    "  --tile-size S        under mpirun: the ranks render S x S tiles (default 64)\n"
    "  -q, --quiet          print only errors and warnings\n"
    "writes OUT and OUT.stats.json (OUT without its extension), each atomically\n";

constexpr std::string_view kSolve =
    "usage: thrifty solve FILE.scene [options]\n"
    "  -o OUT.sol           the solution file; default: the setting image.output with extension .sol\n"
    "  --variant NAME       solve with a variant's radiosity settings and seed\n"
    "  -D Name=value        declare Name before the scene is read\n"
    "  -I DIR               search DIR for included files\n"
    "  --set key=value      override a setting\n"
    "  --threads N          worker threads (0: every core)\n"
    "  --seed N             seed of every random choice\n"
    "  --cache DIR          also keep the solution in DIR (or take it from there)\n"
    "  -q, --quiet          print only errors and warnings\n"
    "writes OUT.sol atomically: the hierarchy, the links and the leaf mesh with its radiosity, and the hashes of\n"
    "the geometry, materials and radiosity settings it was solved from; thrifty render --solution reads it\n";

constexpr std::string_view kExport =
    "usage: thrifty export FILE.scene -o OUT.ply|OUT.glb [options]\n"
    "  -o OUT               .ply (8-bit display colours: exposure and sRGB, as a PNG shows them) or .glb\n"
    "                       (glTF 2.0 binary, COLOR_0 linear); default: image.output with extension .ply\n"
    "  --solution FILE      export a solution file's mesh (checked against the scene) instead of solving\n"
    "  --cache DIR          take the solution from DIR if it is there (and keep it there)\n"
    "  --variant NAME, -D Name=value, -I DIR, --set key=value, --threads N, --seed N, -q: as for render\n"
    "writes the conforming leaf mesh (no T-vertices) with the radiance at each vertex, atomically, through\n"
    "assimp's exporters; any glTF viewer or MeshLab shows it\n";

constexpr std::string_view kCheck =
    "usage: thrifty check FILE.scene [options]\n"
    "  -D Name=value        declare Name before the scene is read\n"
    "  -I DIR               search DIR for included files\n"
    "  --variant NAME       show the settings of a variant\n"
    "  --set key=value      override a setting, as thrifty render would\n"
    "prints counts of objects, triangles, emitters, materials and variants, the cameras, and every setting\n"
    "with its value ('*' marks a value changed from the default)\n";

constexpr std::string_view kCompare =
    "usage: thrifty compare A B [--diff OUT] [--scale S]\n"
    "  --diff OUT           write |A - B| * S to OUT\n"
    "  --scale S            scale of the difference image (default 1)\n"
    "prints the RMSE of the radiance and the mean, 99th percentile and largest CIELAB Delta E\n"
    "(linear sRGB, exposure 1, D65); .png and .jpg are read through the inverse sRGB curve\n";

constexpr std::string_view kMerge =
    "usage: thrifty merge OUT PART...\n"
    "stitches the part files written by thrifty render --tile I/N into OUT (any image format) and\n"
    "OUT.stats.json, atomically; refuses parts of another scene, other settings or another split, and names\n"
    "the missing tiles\n";

}  // namespace

std::string usage_text(Command command) {
  switch (command) {
    case Command::render: return std::string(kRender);
    case Command::check: return std::string(kCheck);
    case Command::compare: return std::string(kCompare);
    case Command::solve: return std::string(kSolve);
    case Command::export_mesh: return std::string(kExport);
    case Command::merge: return std::string(kMerge);
    case Command::none: break;
  }
  return std::string(kGeneral);
}

}  // namespace thrifty::cli
