#!/usr/bin/env python3
"""Regenerates the seed corpora in tests/fuzz/corpus/ (committed; rerun after the sources change):

  corpus/scene/  every file under scenes/, the scene texts of the scene-language tests (tests/unit/lang/*.cpp:
                 the C++ string literals passed to the parse helpers, adjacent literals joined) and the scene
                 examples of docs/scene-language.md;
  corpus/mesh/   the meshes under scenes/ and small OBJ and PLY files (ASCII and both binary byte orders).

Usage: tests/fuzz/make_corpus.py
"""
import hashlib
import pathlib
import re
import struct

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fuzz" / "corpus"

# A camera and a light, as the tests' parse helpers put before their snippets.
PREFIX = ("camera { location <0, 0, -5> look_at <0, 0, 0> }\n"
          "triangle { <0, 9, 0>, <1, 9, 0>, <0, 9, 1> material { diffuse 0.5 emission 1 } }\n")

ESCAPES = {"n": "\n", "t": "\t", "\\": "\\", '"': '"', "'": "'", "0": "\0", "r": "\r"}


def literals(source):
    """Yields (start, end, text) for each C++ string literal, raw or not, outside comments."""
    i = 0
    n = len(source)
    while i < n:
        if source.startswith("//", i):
            i = source.find("\n", i)
            i = n if i < 0 else i
        elif source.startswith("/*", i):
            i = source.find("*/", i) + 2
        elif source.startswith('R"', i) and not (i > 0 and (source[i - 1].isalnum() or source[i - 1] == "_")):
            open_paren = source.index("(", i)
            delimiter = source[i + 2:open_paren]
            close = source.index(")" + delimiter + '"', open_paren)
            i, start = close + len(delimiter) + 2, i
            yield start, i, source[open_paren + 1:close]
        elif source[i] == '"':
            j = i + 1
            text = []
            while source[j] != '"':
                if source[j] == "\\":
                    text.append(ESCAPES.get(source[j + 1], source[j + 1]))
                    j += 2
                else:
                    text.append(source[j])
                    j += 1
            i, start = j + 1, i
            yield start, i, "".join(text)
        elif source[i] == "'":
            j = source.index("'", i + 2 if source[i + 1] == "\\" else i + 1)
            i = j + 1
        else:
            i += 1


def joined_literals(source):
    """Adjacent literals (only white space between them) joined, as the compiler joins them."""
    group, last_end = [], None
    for start, end, text in literals(source):
        if last_end is not None and source[last_end:start].strip() == "":
            group.append(text)
        else:
            if group:
                yield "".join(group)
            group = [text]
        last_end = end
    if group:
        yield "".join(group)


def looks_like_scene(text):
    """Scene text rather than an expected diagnostic, a file name or a message."""
    if len(text) < 4 or ": error:" in text or ": warning:" in text or ": note:" in text:
        return False
    return bool(re.search(r"[{}#;<]|\b(box|sphere|camera|settings|material|triangle|polygon|mesh2)\b", text))


def write(folder, text, suffix):
    data = text.encode() if isinstance(text, str) else text
    name = hashlib.sha1(data).hexdigest()[:16] + suffix
    (OUT / folder).mkdir(parents=True, exist_ok=True)
    (OUT / folder / name).write_bytes(data)


def scene_corpus():
    count = 0
    for path in sorted((ROOT / "scenes").rglob("*")):
        if path.is_file() and path.suffix in (".scene", ".inc"):
            write("scene", path.read_bytes(), ".scene")
            count += 1
    for path in sorted((ROOT / "tests" / "unit" / "lang").glob("*.cpp")):
        for text in joined_literals(path.read_text()):
            if looks_like_scene(text):
                write("scene", text if "camera" in text else PREFIX + text, ".scene")
                count += 1
    for text in deep_seeds():
        write("scene", text, ".scene")
        count += 1
    doc = ROOT / "docs" / "scene-language.md"
    if doc.exists():
        for block in re.findall(r"```(?:scene|pov)?\n(.*?)```", doc.read_text(), re.S):
            if looks_like_scene(block):
                write("scene", block, ".scene")
                count += 1
    return count


# Each recursive construct nested just under and just over the 256-level limit (kMaxSyntaxDepth), small enough for
# the fuzzer's 4 KB inputs, so mutations explore the limit's edges.
DEEP = [
    ("union { ", "box{0,1}", " }"),
    ("(", "1", ")"),
    ("#if (1) ", "box{0,1}", "#end "),
    ("-", "1", ""),
    ("!", "1", ""),
    ("<", "1", ",1,1>"),
    ("1?", "1", ":1"),
    ("rgb ", "1", ""),
    ("material { ", "", "} "),
    ("object { ", "", "} "),
    ("sqrt(", "1", ")"),
]


def deep_seeds():
    for opener, middle, closer in DEEP:
        for depth in (250, 257):
            body = opener * depth + middle + closer * depth
            if opener.startswith(("union", "#if", "object")):
                yield PREFIX + body
            else:
                yield PREFIX + "#declare A = " + body + (";" if closer.strip() != "}" else "")


def ply_binary(big_endian, with_normals):
    order = ">" if big_endian else "<"
    kind = "binary_big_endian" if big_endian else "binary_little_endian"
    props = "property float x\nproperty float y\nproperty float z\n"
    if with_normals:
        props += "property float nx\nproperty float ny\nproperty float nz\n"
    head = (f"ply\nformat {kind} 1.0\nelement vertex 4\n{props}"
            "element face 4\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = b""
    for v in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        body += struct.pack(order + "3f", *v)
        if with_normals:
            body += struct.pack(order + "3f", 0, 0, 1)
    for f in [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]:
        body += struct.pack(order + "B3i", 3, *f)
    return head + body


MESHES = {
    ".obj": [
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        "o cube\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
        "f 1 5 7 3\nf 2 4 8 6\nf 1 2 6 5\nf 3 7 8 4\nf 1 3 4 2\nf 5 6 8 7\n",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf -4 -3 -2\nf -3 -1 -2\n",
        "g a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 6 5\nl 1 2\np 3\n",
        "mtllib none.mtl\nusemtl red\ns 1\nv 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1//1 2//1 3//1\n",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3 5 4\n",
        # A face of more corners than a face may have (1024).
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf " + " ".join(str(1 + i % 3) for i in range(1100)) + "\n",
    ],
    ".ply": [
        "ply\nformat ascii 1.0\ncomment corner tetrahedron\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
        "property list uint8 uint32 vertex_index\nend_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n"
        "0 1 0 9 9 9\n4 0 1 2 3\n",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
        "property int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1\n",
        ply_binary(False, False),
        ply_binary(True, False),
        ply_binary(False, True),
        # An element without properties and one whose rows cannot fit in the file: refused before any row.
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement junk 999999999999999999\nend_header\n" + "\0" * 36,
        "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999999999\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n" + "\0" * 36,
    ],
}


def mesh_corpus():
    count = 0
    for path in sorted((ROOT / "scenes").rglob("*")):
        if path.is_file() and path.suffix in (".obj", ".ply"):
            write("mesh", path.read_bytes(), path.suffix)
            count += 1
    for suffix, texts in MESHES.items():
        for text in texts:
            write("mesh", text, suffix)
            count += 1
    return count


if __name__ == "__main__":
    print(f"scene seeds: {scene_corpus()}, mesh seeds: {mesh_corpus()} (duplicates share a file)")
