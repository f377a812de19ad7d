#include "gather/final_gather/sender_list_cache.h"

#include <tbb/parallel_for.h>

namespace thrifty::gather {

void SenderListCache::use_for(const solver::Solution& solution, std::size_t vertices, int N, bool with_variation,
                              bool with_shafts) {
  const Key key{solution.nodes.size(), solution.links.size(), solution.leaf_mesh.triangle_count(), vertices, N,
                with_variation, with_shafts};
  if (key == key_ && kept_.size() == vertices) return;
  clear();
  key_ = key;
  lists_.resize(vertices);
  kept_.assign(vertices, 0);
}

const VertexSenderList* SenderListCache::find(std::uint32_t v, bool extras) const {
  return v < kept_.size() && kept_[v] >= (extras ? 2 : 1) ? &lists_[v] : nullptr;
}

void SenderListCache::keep(std::uint32_t v, const VertexSenderList& list, bool extras) {
  const std::uint8_t level = extras ? 2 : 1;
  if (v >= kept_.size() || kept_[v] >= level) return;
  const std::size_t held = kept_[v] ? lists_[v].senders.size() : 0;
  if (senders_kept_ - held + list.senders.size() > kMaxSenders) return;
  if (!kept_[v]) ++vertices_kept_;
  lists_[v] = list;
  kept_[v] = level;
  senders_kept_ += list.senders.size() - held;
}

void SenderListCache::keep_all(std::span<const std::uint32_t> vertices, const std::vector<VertexSenderList>& lists,
                               std::span<const std::uint8_t> extras) {
  // Which lists are kept depends on the order (the budget), so it is decided first, one after the other, as keep
  // decides; the copies, the part that costs, are then made in parallel.
  std::vector<std::uint32_t> copy;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::uint32_t v = vertices[i];
    const std::uint8_t level = extras.empty() || extras[i] ? 2 : 1;
    if (v >= kept_.size() || kept_[v] >= level) continue;
    const std::size_t held = kept_[v] ? lists_[v].senders.size() : 0;
    if (senders_kept_ - held + lists[v].senders.size() > kMaxSenders) continue;
    if (!kept_[v]) ++vertices_kept_;
    kept_[v] = level;
    senders_kept_ += lists[v].senders.size() - held;
    copy.push_back(v);
  }
  tbb::parallel_for(std::size_t(0), copy.size(), [&](std::size_t k) { lists_[copy[k]] = lists[copy[k]]; });
}

void SenderListCache::clear() {
  key_ = Key{};
  lists_.clear();
  lists_.shrink_to_fit();
  kept_.clear();
  vertices_kept_ = senders_kept_ = 0;
}

}  // namespace thrifty::gather
