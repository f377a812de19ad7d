#pragma once
/// Sender lists kept from one render to the next of the same solution (docs/gather.md, "Reuse across renders").
/// A vertex's list (paper 2.2, 2.4: the links pushed to the triangles around it, lifted and summed into senders
/// with their sample numbers) depends on the solution, N and whether variations and shafts are asked for, never
/// on the camera: the next frame of a camera path, or another camera, copies it instead of pushing the links
/// again, and gets the list bit for bit. The vertex pass, the drop of invisible senders and the classification
/// depend on which vertices the pixels need, so they still run per render, on the copies.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gather/final_gather/vertex_senders.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// The lists of the vertices earlier renders listed. Holds at most kMaxSenders senders in all (about 0.9 GB);
/// past that it keeps no new list, and the renders push those vertices' links as before. Its owner clears it when
/// the solution changes. Not thread-safe: one render at a time.
class SenderListCache {
 public:
  static constexpr std::size_t kMaxSenders = std::size_t(1) << 25;

  /// Empties the cache unless it holds lists of `solution` (its sizes) made with these parameters; then sizes it
  /// for `vertices` leaf-mesh vertices.
  void use_for(const solver::Solution& solution, std::size_t vertices, int N, bool with_variation,
               bool with_shafts);

  /// Vertex v's kept list, or null; with `extras`, only a list that was kept with its bounds and shaft flags
  /// (collect_vertex_senders' `extras`: a vertex that gets the vertex pass reads them).
  const VertexSenderList* find(std::uint32_t v, bool extras = true) const;

  /// Keeps a copy of v's list, made with or without its `extras`, unless the cache is full or holds one already
  /// (a list with extras replaces one without).
  void keep(std::uint32_t v, const VertexSenderList& list, bool extras = true);

  /// keep(vertices[i], lists[vertices[i]], extras[i]) for every i in order (`extras` empty: all with them), the
  /// lists copied in parallel: the same lists kept as by the calls one after the other.
  void keep_all(std::span<const std::uint32_t> vertices, const std::vector<VertexSenderList>& lists,
                std::span<const std::uint8_t> extras = {});

  /// Forgets every list.
  void clear();

  std::size_t vertices_kept() const { return vertices_kept_; }
  std::size_t senders_kept() const { return senders_kept_; }

 private:
  struct Key {
    std::size_t nodes = 0, links = 0, leaf_triangles = 0, vertices = 0;
    int N = 0;
    bool with_variation = false, with_shafts = false;
    bool operator==(const Key&) const = default;
  };
  Key key_;
  std::vector<VertexSenderList> lists_;
  std::vector<std::uint8_t> kept_;  // per vertex: 0 none, 1 kept without its extras, 2 with them
  std::size_t vertices_kept_ = 0, senders_kept_ = 0;
};

}  // namespace thrifty::gather
