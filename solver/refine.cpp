#include "solver/refine.h"

#include <algorithm>
#include <atomic>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "lang/scene/statistics.h"
#include "solver/hierarchy.h"
#include "solver/link_estimate.h"
#include "solver/ordered.h"
#include "solver/visibility.h"

namespace thrifty::solver {
namespace {

enum class Action : std::uint8_t { keep, need_visibility, split_receiver, split_sender, split_both };

// A cluster's self-link, and a link whose cluster end overlaps the other end, have no usable estimate at all: they
// are split while the light they could carry (their power per unit form factor, at F = 1) exceeds this share of
// the refinement threshold.
constexpr double kUnboundedShare = 1e-2;
// Of a receiver whose links' errors sum past the threshold, the links with the largest errors move to its
// children until what stays sums to at most this share of the threshold.
constexpr double kReceiverKeepShare = 0.25;

// The most links refinement may hold: this many per input triangle, and at least kMinLinkBudget.
constexpr std::size_t kLinksPerTriangle = 64;
constexpr std::size_t kMinLinkBudget = 1'000'000;

WorkLink make_link(const SolverState& state, NodeId r, NodeId s, bool& usable) {
  LinkEstimate e = estimate_link(state, r, s);
  WorkLink w;
  w.link.receiver = r;
  w.link.sender = s;
  w.link.F = e.F;
  w.link.Fmin = e.Fmin;
  w.link.Fmax = e.Fmax;
  usable = e.Fmax > 0.0f;
  return w;
}

// Paper 2 (HR oracle) / docs/solver.md S3: the power estimate A_r * Y(rho_r B_s) per unit of form factor.
double power_per_form_factor(const SolverState& state, const WorkLink& w) {
  const Node& r = state.solution.nodes[w.link.receiver];
  const Node& s = state.solution.nodes[w.link.sender];
  return static_cast<double>(r.area) * luminance(r.rho * s.B);
}

// The oracle's bound on what a light inside a cluster sender gives the receiver (W per unit visibility): the
// isotropic estimate spreads the light's power over the cluster's whole sphere, which is far too little next to
// the light, and with overlapping bounding spheres Fmax = 1 times the cluster's mean B does not bound it either.
// The emitting members' own sphere bounds their form factor: A_e / (pi dmin^2), clamped to 1.
double emitter_error(const SolverState& state, const WorkLink& w) {
  const Node& s = state.solution.nodes[w.link.sender];
  const NodeExtra& e = state.extra[w.link.sender];
  if (s.kind != NodeKind::cluster || !(e.emitting_area > 0.0f)) return 0.0;
  const Node& r = state.solution.nodes[w.link.receiver];
  float dmin = glm::length(e.emitter_centre - r.centroid) - e.emitter_radius - r.radius;
  float F = dmin > 0.0f ? std::min(1.0f, e.emitting_area / (glm::pi<float>() * dmin * dmin)) : 1.0f;
  return static_cast<double>(r.area) * luminance(r.rho * (e.emitted / e.emitting_area)) * F;
}

// A link with a cluster at either end whose bounding spheres overlap: the isotropic formula has no meaning
// there. As a receiver it gave a sphere's bottom 0.94 from the floor beneath it, where the analytic value is 0.63;
// as a sender, a bookcase seen from one of its books 2 mm from the next gave a form factor of a third of the
// truth, and its uniform sample pairs, which land mostly on faces the book cannot see, V = 0 where the book sees
// its neighbour over half its hemisphere. Such a link is split whatever its visibility, and well below the
// threshold (kUnboundedShare), until neither end is a cluster or the two no longer overlap.
bool near_cluster_link(const SolverState& state, const Link& l) {
  const Node& r = state.solution.nodes[l.receiver];
  const Node& s = state.solution.nodes[l.sender];
  if (r.kind != NodeKind::cluster && s.kind != NodeKind::cluster) return false;
  return glm::length(s.centroid - r.centroid) <= r.radius + s.radius;
}

Action choose_split(const SolverState& state, const WorkLink& w) {
  const std::vector<Node>& nodes = state.solution.nodes;
  NodeId r = w.link.receiver, s = w.link.sender;
  if (r == s) return Action::split_both;
  bool r_ok = splittable(state, r), s_ok = splittable(state, s);
  bool areas = nodes[r].kind == NodeKind::surface && nodes[s].kind == NodeKind::surface;
  bool receiver_larger = node_size(nodes[r], areas) >= node_size(nodes[s], areas);
  if (r_ok && (receiver_larger || !s_ok)) return Action::split_receiver;
  return s_ok ? Action::split_sender : Action::keep;
}

// The oracle's error of a traced link (docs/solver.md S3): a partial link may vary over [0, Fmax].
double link_error(const SolverState& state, const WorkLink& w) {
  const Link& l = w.link;
  double eps = power_per_form_factor(state, w) * (l.partial ? l.Fmax : l.V * (l.Fmax - l.Fmin));
  return std::max(eps, emitter_error(state, w) * (l.partial ? 1.0 : l.V));
}

// The oracle with the visibility known (docs/solver.md S3).
Action decide_with_visibility(const SolverState& state, const WorkLink& w) {
  const Link& l = w.link;
  const double unbounded = kUnboundedShare * state.threshold;
  if (l.receiver == l.sender) return power_per_form_factor(state, w) > unbounded ? Action::split_both : Action::keep;
  // A cluster pushes what it receives to every surface inside; if some of them are hidden from the sender,
  // that would carry light through walls. So a partly visible cluster receiver is always split.
  if (l.partial && state.solution.nodes[l.receiver].kind == NodeKind::cluster) return Action::split_receiver;
  if (near_cluster_link(state, l) && power_per_form_factor(state, w) > unbounded) return choose_split(state, w);
  return link_error(state, w) > state.threshold ? choose_split(state, w) : Action::keep;
}

// Before tracing: a link whose worst case (Vlo = 0, Vhi = 1) passes is kept; one that fails even when fully
// visible is split at once; only the links in between need their shadow rays to decide.
Action decide_without_visibility(const SolverState& state, const WorkLink& w) {
  const Link& l = w.link;
  double power = power_per_form_factor(state, w);
  // A cluster's self-link carries nothing (F = 0) until it is split, so whatever its members exchange is lost
  // while it stands, however small the cluster: a book's side 2 mm from the next book received nothing at all
  // from it (B at 0.4 of the exact value in a furnace). It is split well below the threshold (kUnboundedShare).
  const double unbounded = kUnboundedShare * state.threshold;
  if (l.receiver == l.sender) return power > unbounded ? Action::split_both : Action::need_visibility;
  if (near_cluster_link(state, l) && power > unbounded) {
    Action split = choose_split(state, w);
    if (split != Action::keep) return split;
  }
  const double light = emitter_error(state, w);
  if (std::max(power * l.Fmax, light) <= state.threshold) return Action::need_visibility;
  Action split = choose_split(state, w);
  if (split == Action::keep) return Action::need_visibility;
  return std::max(power * (l.Fmax - l.Fmin), light) > state.threshold ? split : Action::need_visibility;
}

// True if the oracle splits the link once its rays find it partial: decide_with_visibility reads V only for links
// that are not partial, so a partial link's V is never used (its finer links get their own rays).
bool splits_if_partial(const SolverState& state, const WorkLink& w) {
  WorkLink partial = w;
  partial.link.partial = true;
  return decide_with_visibility(state, partial) >= Action::split_receiver;
}

// `stop`: the pass keeps every link (budget, cancelled), so each needs its whole estimate.
void trace_links(const SolverState& state, WorkLinks& work, const std::vector<Action>& action, bool stop,
                 RefineCounters& counters) {
  scene::Stopwatch clock;
  std::vector<std::uint32_t> rays(work.size(), 0);
  tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t i) {
    if (action[i] != Action::need_visibility) return;
    work[i].has_visibility = true;
    if (work[i].link.receiver == work[i].link.sender) {
      work[i].link.V = 0.0f;
      return;
    }
    VisibilityEstimate v = estimate_visibility(state, work[i].link.receiver, work[i].link.sender,
                                               !stop && splits_if_partial(state, work[i]));
    work[i].link.V = v.V;
    work[i].link.partial = v.partial;
    work[i].blocked = v.blocked;
    rays[i] = v.rays;
  });
  for (std::uint32_t n : rays) counters.shadow_rays += n;
  counters.visibility_seconds += clock.seconds();
}

// The children pairs that replace a split link, in a fixed order.
void child_pairs(const SolverState& state, const WorkLink& w, Action a, std::vector<std::pair<NodeId, NodeId>>& out) {
  const std::vector<Node>& nodes = state.solution.nodes;
  NodeId r = w.link.receiver, s = w.link.sender;
  out.clear();
  if (a == Action::split_receiver) {
    for (std::uint32_t k = 0; k < nodes[r].child_count; ++k) out.emplace_back(nodes[r].first_child + k, s);
  } else if (a == Action::split_sender) {
    for (std::uint32_t k = 0; k < nodes[s].child_count; ++k) out.emplace_back(r, nodes[s].first_child + k);
  } else {
    const Node& c = nodes[r];
    for (std::uint32_t i = 0; i < c.child_count; ++i)
      for (std::uint32_t j = 0; j < c.child_count; ++j) {
        NodeId a_id = c.first_child + i, b_id = c.first_child + j;
        if (a_id == b_id && nodes[a_id].kind == NodeKind::surface) continue;  // a flat triangle cannot see itself
        out.emplace_back(a_id, b_id);
      }
  }
}

std::uint32_t child_pair_count(const SolverState& state, const WorkLink& w, Action a) {
  const std::vector<Node>& nodes = state.solution.nodes;
  if (a == Action::split_receiver) return nodes[w.link.receiver].child_count;
  if (a == Action::split_sender) return nodes[w.link.sender].child_count;
  std::uint32_t n = nodes[w.link.receiver].child_count, count = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    count += n - (nodes[nodes[w.link.receiver].first_child + i].kind == NodeKind::surface ? 1 : 0);
  return count;
}

// Builds the finer links of every split link, in link order, dropping those that cannot carry light.
WorkLinks split_links(const SolverState& state, const WorkLinks& work, const std::vector<Action>& action) {
  const std::size_t n = work.size();
  const std::vector<std::size_t> offset = ordered_offsets(n, [&](std::size_t i) -> std::size_t {
    return action[i] >= Action::split_receiver ? child_pair_count(state, work[i], action[i]) : 0;
  });
  WorkLinks next(offset[n]);
  std::vector<std::uint8_t> usable(offset[n], 0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (action[i] < Action::split_receiver) return;
    std::vector<std::pair<NodeId, NodeId>> pairs;
    child_pairs(state, work[i], action[i], pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      bool ok = false;
      next[offset[i] + k] = make_link(state, pairs[k].first, pairs[k].second, ok);
      usable[offset[i] + k] = ok ? 1 : 0;
    }
  });
  return ordered_compact(next, [&](std::size_t k) { return usable[k] != 0; });
}

// The node each link's action splits, kNoNode where it splits none (a cluster, or a self-link, splits nothing
// new: its children exist).
std::vector<NodeId> split_targets(const WorkLinks& work, const std::vector<Action>& action) {
  std::vector<NodeId> targets(work.size(), kNoNode);
  tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t i) {
    if (action[i] == Action::split_receiver) targets[i] = work[i].link.receiver;
    if (action[i] == Action::split_sender) targets[i] = work[i].link.sender;
  });
  return targets;
}

// A kept link, by its part and its index in it (KeptLinks).
struct Place {
  std::uint32_t part = 0;
  std::uint32_t index = 0;
};

// The links a round keeps, pass after pass, as parts joined only when the whole list is needed: appending to one
// vector copied every kept link again at each growth, serially.
class KeptLinks {
 public:
  std::size_t size() const { return size_; }

  // Appends the links of `work` that are not split, in order, and counts the others. Their receivers are marked
  // in `fresh` (sized to the nodes here) for the receiver rule.
  void keep_unsplit(const WorkLinks& work, const std::vector<Action>& action, RefineCounters& counters,
                    std::vector<std::uint8_t>& fresh) {
    parts_.push_back(ordered_compact(work, [&](std::size_t i) { return action[i] < Action::split_receiver; }));
    counters.splits += work.size() - parts_.back().size();
    size_ += parts_.back().size();
    const WorkLinks& added = parts_.back();
    tbb::parallel_for(std::size_t(0), added.size(), [&](std::size_t i) {
      std::atomic_ref<std::uint8_t>(fresh[added[i].link.receiver]).store(1, std::memory_order_relaxed);
    });
  }

  // The parts, in the order kept. A link taken out (remove) may stay in its part with receiver kNoNode.
  const std::vector<WorkLinks>& parts() const { return parts_; }

  // Takes the links at `places` out: they are only marked, as compacting a part of millions of links for the few
  // a receiver hands on was most of what the receiver rule cost. A part is compacted once an eighth of it is
  // marked, which bounds the memory the marked links hold (the library's peak grew by 8% without it).
  void remove(const std::vector<Place>& places) {
    removed_.resize(parts_.size(), 0);
    for (const Place& at : places) {
      parts_[at.part][at.index].link.receiver = kNoNode;
      ++removed_[at.part];
    }
    size_ -= places.size();
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      if (removed_[p] == 0 || removed_[p] * 8 < parts_[p].size()) continue;
      parts_[p] = live(parts_[p]);
      removed_[p] = 0;
    }
  }

  // Every kept link, in the order kept; the parts are emptied. Marked links leave their parts first, part by
  // part, so that no more than the parts and their concatenation are held at once.
  WorkLinks take() {
    removed_.resize(parts_.size(), 0);
    for (std::size_t p = 0; p < parts_.size(); ++p)
      if (removed_[p] > 0) parts_[p] = live(parts_[p]);
    WorkLinks all = parts_.size() == 1 ? std::move(parts_.front()) : ordered_concat(parts_);
    parts_.clear();
    removed_.clear();
    size_ = 0;
    return all;
  }

 private:
  static WorkLinks live(const WorkLinks& links) {
    return ordered_compact(links, [&](std::size_t i) { return links[i].link.receiver != kNoNode; });
  }

  std::vector<WorkLinks> parts_;
  std::size_t size_ = 0;                // links kept and not removed
  std::vector<std::size_t> removed_;    // per part: links marked removed
};

}  // namespace

WorkLinks initial_links(const SolverState& state) {
  const Solution& sol = state.solution;
  WorkLinks links;
  if (sol.root == kNoNode) return links;
  if (state.settings.clustering) {
    WorkLink self;
    self.link.receiver = self.link.sender = sol.root;
    self.link.Fmax = 1.0f;
    links.push_back(self);
    return links;
  }
  // Clustering off: every ordered pair of input triangles that can exchange light (quadratic).
  const std::size_t n = sol.triangle_root.size();
  std::vector<std::vector<WorkLink>> per_receiver(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      bool ok = false;
      WorkLink w = make_link(state, sol.triangle_root[i], sol.triangle_root[j], ok);
      if (ok) per_receiver[i].push_back(w);
    }
  });
  for (auto& v : per_receiver) links.insert(links.end(), v.begin(), v.end());
  return links;
}

// docs/solver.md S6, the receiver's own error: each link into a coarse surface may pass the threshold while
// their errors, which add up over the receiver (a floor piece half under a block, lit by a hundred wall pieces
// each partly hidden), do not. Receivers whose links' errors sum past the threshold give their links to their
// children. Returns those links, taken out of `kept` (which keeps its order), ready for split_links.
//
// Only the receivers marked `fresh` (new kept links since the last call; the marks are cleared) are looked at:
// B does not change within a round, so every other receiver has the links and errors it had when it was last
// found under the threshold, or has just handed its costliest links on, leaving at most kReceiverKeepShare of it
// (docs/solver.md "Less work per link": looking at every link again after each pass was a tenth of the solve).
WorkLinks over_receivers(SolverState& state, KeptLinks& kept, std::vector<std::uint8_t>& fresh,
                         RefineCounters& counters) {
  const std::vector<WorkLinks>& parts = kept.parts();
  // The links into fresh receivers, in link order (parts in order, each in its order).
  std::vector<Place> places;
  for (std::uint32_t p = 0; p < parts.size(); ++p) {
    const WorkLinks& part = parts[p];
    const std::vector<std::size_t> at = ordered_offsets(
        part.size(), [&](std::size_t i) -> std::size_t {
          const NodeId r = part[i].link.receiver;
          return r != kNoNode && fresh[r] != 0 ? 1 : 0;
        });
    const std::size_t base = places.size();
    places.resize(base + at.back());
    tbb::parallel_for(std::size_t(0), part.size(), [&](std::size_t i) {
      if (at[i + 1] != at[i]) places[base + at[i]] = {p, static_cast<std::uint32_t>(i)};
    });
  }
  std::fill(fresh.begin(), fresh.end(), std::uint8_t(0));
  auto link_at = [&](std::size_t k) -> const WorkLink& { return parts[places[k].part][places[k].index]; };
  const std::size_t n = places.size();
  std::vector<double> error(n, 0.0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) {
    const WorkLink& w = link_at(k);
    if (w.link.receiver != w.link.sender) error[k] = link_error(state, w);
  });
  // Grouped by receiver, each group in link order: the keys are unique, so the order is one whatever the thread
  // count.
  std::vector<std::uint64_t, FillLater<std::uint64_t>> keys(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) {
    keys[k] = (std::uint64_t(link_at(k).link.receiver) << 32) | k;
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  auto place_of = [&](std::size_t g) { return static_cast<std::uint32_t>(keys[g]); };
  const std::vector<std::size_t> at = ordered_offsets(n, [&](std::size_t g) -> std::size_t {
    return g == 0 || keys[g] >> 32 != keys[g - 1] >> 32 ? 1 : 0;
  });
  std::vector<std::size_t> starts(at[n] + 1, n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t g) {
    if (at[g + 1] != at[g]) starts[at[g]] = g;
  });
  // Of an over receiver's links, those with the largest errors move to its children, until what stays sums to at
  // most kReceiverKeepShare of the threshold: moving every link multiplied the cheap ones fourfold too, level after
  // level (the bookcase furnace ran into the link budget). Each receiver is decided on its own, in parallel; its
  // links' errors are summed in link order, as a serial loop would.
  std::vector<std::uint8_t> move(n, 0);
  tbb::parallel_for(std::size_t(0), starts.size() - 1, [&](std::size_t g) {
    const NodeId r = static_cast<NodeId>(keys[starts[g]] >> 32);
    double total = 0.0;
    for (std::size_t k = starts[g]; k < starts[g + 1]; ++k) total += error[place_of(k)];
    if (state.solution.nodes[r].kind != NodeKind::surface || !(total > state.threshold) || !splittable(state, r))
      return;
    std::vector<std::uint32_t> candidates;
    for (std::size_t k = starts[g]; k < starts[g + 1]; ++k)
      if (link_at(place_of(k)).link.sender != r) candidates.push_back(place_of(k));
    std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
      return error[a] != error[b] ? error[a] > error[b] : a < b;
    });
    double remaining = total;
    for (std::uint32_t k : candidates) {
      if (remaining <= kReceiverKeepShare * state.threshold) break;
      move[k] = 1;
      remaining -= error[k];
    }
  });
  std::vector<Place> moved_places = ordered_compact(places, [&](std::size_t k) { return move[k] != 0; });
  WorkLinks over(moved_places.size());
  tbb::parallel_for(std::size_t(0), moved_places.size(), [&](std::size_t k) {
    over[k] = parts[moved_places[k].part][moved_places[k].index];
  });
  kept.remove(moved_places);
  // New children in link order (split_surfaces), so node ids never depend on scheduling.
  std::vector<NodeId> targets(over.size());
  for (std::size_t i = 0; i < over.size(); ++i) targets[i] = over[i].link.receiver;
  split_surfaces(state, targets);
  counters.splits += over.size();
  return over;
}

void refine_round(SolverState& state, WorkLinks& links, RefineCounters& counters,
                  const scene::Progress& progress) {
  WorkLinks work = std::move(links);
  KeptLinks kept;
  std::vector<std::uint8_t> fresh;  // per node: took kept links since the receiver rule last looked (over_receivers)
  // The link budget: refinement can run away (docs/solver.md S6: the bookcase furnace with the near rule gated at
  // the threshold), so past this many links a round keeps what it has, like a cancelled one.
  const std::size_t budget = std::max<std::size_t>(kMinLinkBudget, kLinksPerTriangle * state.geometry.triangles.size());
  while (!work.empty()) {
    const bool over_budget = work.size() + kept.size() > budget;
    if (over_budget) counters.over_budget = true;
    const bool stop = progress.cancelled() || over_budget;
    std::vector<Action> action(work.size());
    // Paper 2 / docs/solver.md S3: the oracle, first without visibility, then with it where it decides.
    tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t i) {
      if (stop) action[i] = work[i].has_visibility ? Action::keep : Action::need_visibility;
      else action[i] = work[i].has_visibility ? decide_with_visibility(state, work[i])
                                              : decide_without_visibility(state, work[i]);
    });
    trace_links(state, work, action, stop, counters);
    tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t i) {
      if (action[i] == Action::need_visibility) action[i] = stop ? Action::keep : decide_with_visibility(state, work[i]);
      if (action[i] >= Action::split_receiver && work[i].link.receiver == work[i].link.sender &&
          state.solution.nodes[work[i].link.receiver].kind == NodeKind::surface)
        action[i] = Action::keep;
    });
    // New surface children are numbered in link order (split_surfaces), so node ids never depend on scheduling.
    split_surfaces(state, split_targets(work, action));
    fresh.resize(state.solution.nodes.size(), 0);
    kept.keep_unsplit(work, action, counters, fresh);
    work = split_links(state, work, action);
    if (work.empty() && !stop) {
      WorkLinks over = over_receivers(state, kept, fresh, counters);
      work = split_links(state, over, std::vector<Action>(over.size(), Action::split_receiver));
    }
  }
  links = kept.take();
}

}  // namespace thrifty::solver
