#include "gather/final_gather/sender_list_cache.h"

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

void SenderListCache::clear() {
  key_ = Key{};
  lists_.clear();
  lists_.shrink_to_fit();
  kept_.clear();
  vertices_kept_ = senders_kept_ = 0;
}

}  // namespace thrifty::gather
