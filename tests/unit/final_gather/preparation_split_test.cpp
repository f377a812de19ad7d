// The final gather's preparation shared among the parts of a job (gather/final_gather/preparation_split.h), the
// parts played by threads of this process over an exchange in memory: the split is fixed and covers the listed
// vertices once; K parts end with the gather of one process, bit for bit, for thrifty (both oracles) and brute;
// bytes of the wrong part, or with a vertex lost, added or out of order, are refused.
#include "gather/final_gather/preparation_split.h"

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "gather/final_gather/final_gather.h"
#include "hand_solution.h"

namespace thrifty::gather {
namespace {

// Where K threads meet: each round, every member's bytes go to every member, part 0 first.
class Room {
 public:
  explicit Room(int parts) : parts_(parts), slots_(static_cast<std::size_t>(parts)) {}
  int parts() const { return parts_; }
  std::vector<std::vector<std::uint8_t>> meet(int part, std::vector<std::uint8_t> mine) {
    std::unique_lock lock(mutex_);
    slots_[static_cast<std::size_t>(part)] = std::move(mine);
    const int round = round_;
    if (++arrived_ == parts_) {
      met_ = std::move(slots_);
      slots_.assign(static_cast<std::size_t>(parts_), {});
      arrived_ = 0;
      ++round_;
      woken_.notify_all();
    } else {
      woken_.wait(lock, [&] { return round_ != round; });
    }
    return met_;
  }

 private:
  int parts_;
  std::mutex mutex_;
  std::condition_variable woken_;
  std::vector<std::vector<std::uint8_t>> slots_, met_;
  int arrived_ = 0, round_ = 0;
};

// One member; `spoil` may change what the member receives (the same change for every member).
class Member final : public PreparationExchange {
 public:
  using Spoil = std::function<void(std::vector<std::vector<std::uint8_t>>&)>;
  Member(Room& room, int part, Spoil spoil = {}) : room_(room), part_(part), spoil_(std::move(spoil)) {}
  int part() const override { return part_; }
  int parts() const override { return room_.parts(); }
  std::vector<std::vector<std::uint8_t>> all_gather(std::vector<std::uint8_t> mine) override {
    std::vector<std::vector<std::uint8_t>> all = room_.meet(part_, std::move(mine));
    if (spoil_ && rounds_++ == 0) spoil_(all);
    return all;
  }

 private:
  Room& room_;
  int part_;
  Spoil spoil_;
  int rounds_ = 0;
};

testing::HandScene lit_floor() {
  testing::HandSceneSpec spec;
  spec.grid = 20;
  spec.lights.push_back({glm::vec3(0.2f, -0.1f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.lights.push_back({glm::vec3(-0.6f, 0.5f, 0.7f), 0.3f, glm::vec3(0.4f, 0.5f, 0.9f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  return testing::make_hand_scene(spec);
}

scene::Settings settings_of(scene::GatherMethod method, scene::Oracle oracle) {
  scene::Settings s;
  s.gather.method = method;
  s.gather.oracle = oracle;
  s.gather.jnd = 1.0;
  s.gather.samples = 48;
  s.image.exposure = 1.0;
  return s;
}

// Pixel samples per triangle as an image would give them: some unseen, some seen by too few to earn the vertex
// pass, some by many, so that every kind of vertex is there.
std::vector<std::uint32_t> seen_by(const solver::Solution& s) {
  std::vector<std::uint32_t> samples(s.leaf_mesh.triangle_count());
  for (std::size_t t = 0; t < samples.size(); ++t) samples[t] = static_cast<std::uint32_t>((t * 7) % 5);
  return samples;
}

// K parts, one thread each, preparing one gather together.
std::vector<std::unique_ptr<FinalGather>> shared_gathers(const testing::HandScene& hs, const scene::Settings& settings,
                                                         std::span<const std::uint32_t> samples, int parts,
                                                         Member::Spoil spoil = {}) {
  Room room(parts);
  std::vector<std::unique_ptr<FinalGather>> gathers(static_cast<std::size_t>(parts));
  std::vector<std::string> errors(static_cast<std::size_t>(parts));
  std::vector<std::thread> threads;
  for (int p = 0; p < parts; ++p)
    threads.emplace_back([&, p] {
      Member member(room, p, spoil);
      try {
        gathers[static_cast<std::size_t>(p)] = std::make_unique<FinalGather>(
            *hs.geometry, hs.solution, settings, scene::silent_progress(), samples, nullptr, nullptr, &member);
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(p)] = e.what();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  return gathers;
}

bool same_bits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PreparationSplit, TheSplitIsFixedContiguousAndCoversTheListedVertices) {
  testing::HandScene hs = lit_floor();
  VertexAdjacency adjacency = build_vertex_adjacency(hs.solution.leaf_mesh);
  std::vector<std::uint32_t> samples = seen_by(hs.solution);
  VertexRoles roles = assign_roles(hs.solution.leaf_mesh, adjacency, samples, true, false);
  ASSERT_GT(roles.listed.size(), 20u);
  ASSERT_GT(roles.valued.size(), 0u);
  ASSERT_LT(roles.valued.size(), roles.listed.size());
  for (int parts : {1, 2, 3, 7, 1000}) {
    VertexSplit split = split_vertices(hs.solution, adjacency, roles, 48, parts);
    ASSERT_GE(split.bounds.size(), static_cast<std::size_t>(parts) + 1);
    EXPECT_EQ((split.bounds.size() - 1) % static_cast<std::size_t>(parts), 0u) << parts;  // as many blocks each
    EXPECT_EQ(split.bounds.front(), 0u);
    EXPECT_EQ(split.bounds.back(), adjacency.vertex_count());
    for (std::size_t b = 0; b + 1 < split.bounds.size(); ++b) EXPECT_LE(split.bounds[b], split.bounds[b + 1]) << parts;
    std::vector<int> owner(adjacency.vertex_count(), -1);
    std::size_t busy = 0;
    for (int p = 0; p < parts; ++p) {
      std::vector<std::uint32_t> mine = split.share(roles.listed, p);
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end())) << parts;
      for (std::uint32_t v : mine) {
        EXPECT_EQ(owner[v], -1) << parts << ": vertex " << v << " in two parts";
        owner[v] = p;
      }
      busy += mine.empty() ? 0 : 1;
    }
    for (std::uint32_t v : roles.listed) EXPECT_GE(owner[v], 0) << parts << ": vertex " << v << " in no part";
    // Blocks of about equal cost: with many vertices a part, none is left idle. (With more parts than vertices
    // some must be, and a cheap vertex may share a block's span with its neighbour.)
    if (4 * static_cast<std::size_t>(parts) <= roles.listed.size()) EXPECT_EQ(busy, static_cast<std::size_t>(parts));
    EXPECT_EQ(split.bounds, split_vertices(hs.solution, adjacency, roles, 48, parts).bounds);
  }
}

TEST(PreparationSplit, KPartsEndWithTheGatherOfOneProcess) {
  testing::HandScene hs = lit_floor();
  std::vector<std::uint32_t> samples = seen_by(hs.solution);
  const auto& mesh = hs.solution.leaf_mesh;
  const glm::vec2 where[] = {{0.2f, 0.3f}, {0.6f, 0.1f}, {0.05f, 0.9f}};
  struct Case {
    scene::GatherMethod method;
    scene::Oracle oracle;
  };
  for (Case c : {Case{scene::GatherMethod::thrifty, scene::Oracle::vertex},
                 Case{scene::GatherMethod::thrifty, scene::Oracle::link},
                 Case{scene::GatherMethod::brute, scene::Oracle::vertex}}) {
    const scene::Settings settings = settings_of(c.method, c.oracle);
    FinalGather one(*hs.geometry, hs.solution, settings, scene::silent_progress(), samples);
    const PreparationFigures& f1 = one.preparation();
    if (c.method == scene::GatherMethod::thrifty) {
      ASSERT_GT(f1.vertices_prepared, 0.0);
      ASSERT_GT(f1.fraction_vis_sampled, 0.0);
      ASSERT_LT(f1.fraction_vis_sampled, 1.0);  // some pairs interpolated: the classes matter
    }
    for (int parts : {2, 3, 5}) {
      if (parts == 2) {  // blocks dealt in turn, several a part
        VertexAdjacency adjacency = build_vertex_adjacency(mesh);
        VertexRoles roles = assign_roles(mesh, adjacency, samples, c.method == scene::GatherMethod::thrifty,
                                         c.oracle == scene::Oracle::vertex);
        ASSERT_GE(split_vertices(hs.solution, adjacency, roles, settings.gather.samples, parts).bounds.size(), 5u);
      }
      const std::string label = std::string(to_string(c.method)) + " " + std::string(to_string(c.oracle)) + " " +
                                std::to_string(parts) + " parts";
      std::vector<std::unique_ptr<FinalGather>> gathers = shared_gathers(hs, settings, samples, parts);
      for (int p = 0; p < parts; ++p) {
        const FinalGather& g = *gathers[static_cast<std::size_t>(p)];
        const PreparationFigures& f = g.preparation();
        ASSERT_EQ(f.parts.size(), static_cast<std::size_t>(parts)) << label;
        // A triangle on a border between shares is pushed by both parts, as one on a chunk border is.
        double links = 0.0;
        for (const PartFigures& q : f.parts) links += q.leaf_links;
        EXPECT_EQ(f.leaf_links, links) << label;
        EXPECT_GE(f.leaf_links, f1.leaf_links) << label;
        EXPECT_EQ(f.vertex_shadow_rays, f1.vertex_shadow_rays) << label;
        EXPECT_EQ(f.dropped_invisible_senders, f1.dropped_invisible_senders) << label;
        EXPECT_EQ(f.fraction_vis_sampled, f1.fraction_vis_sampled) << label;
        EXPECT_EQ(f.fraction_ff_sampled, f1.fraction_ff_sampled) << label;
        EXPECT_EQ(f.senders_per_vertex, f1.senders_per_vertex) << label;
        EXPECT_GT(f.exchange_bytes, 0.0) << label;
        double listed = 0.0;
        for (const PartFigures& q : f.parts) listed += q.vertices_listed;
        EXPECT_EQ(listed, f1.vertices_listed) << label;  // the shares cover the listed vertices once
        for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
          for (glm::vec2 uv : where) {
            SampleCounts a, b;
            glm::vec3 La = one.radiance(t, uv.x, uv.y, a), Lb = g.radiance(t, uv.x, uv.y, b);
            ASSERT_TRUE(same_bits(La, Lb)) << label << ", part " << p << ", triangle " << t;
            ASSERT_EQ(a.visibility, b.visibility) << label << ", triangle " << t;
            ASSERT_EQ(a.form_factor, b.form_factor) << label << ", triangle " << t;
          }
      }
    }
  }
}

TEST(PreparationSplit, ASpoiledExchangeIsRefused) {
  testing::HandScene hs = lit_floor();
  std::vector<std::uint32_t> samples = seen_by(hs.solution);
  const scene::Settings settings = settings_of(scene::GatherMethod::thrifty, scene::Oracle::link);
  // Two parts' bytes in each other's place.
  EXPECT_THROW(shared_gathers(hs, settings, samples, 3, [](auto& all) { std::swap(all[0], all[1]); }),
               std::runtime_error);
  // The last vertex of a part cut off.
  VertexAdjacency adjacency = build_vertex_adjacency(hs.solution.leaf_mesh);
  VertexRoles roles = assign_roles(hs.solution.leaf_mesh, adjacency, samples, true, false);
  std::vector<VertexSenderList> lists(adjacency.vertex_count());
  for (std::uint32_t v : roles.listed) {
    lists[v].senders.resize(1 + v % 3);
    lists[v].invisible.assign(lists[v].senders.size(), 0);
    for (VertexSender& s : lists[v].senders) s.sender = v, s.N = 2.5f;
  }
  std::span<const std::uint32_t> share(roles.listed.data(), 10);
  std::vector<std::uint8_t> bytes = encode_lists(1, share, lists);
  std::vector<VertexSenderList> into(lists.size());
  decode_lists(bytes, 1, share, into);
  for (std::uint32_t v : share) {
    ASSERT_EQ(into[v].senders.size(), lists[v].senders.size());
    EXPECT_EQ(into[v].senders[0].sender, v);
  }
  EXPECT_THROW(decode_lists(bytes, 2, share, into), std::runtime_error);               // another part's
  EXPECT_THROW(decode_lists(bytes, 1, share.first(9), into), std::runtime_error);      // one vertex too many
  std::vector<std::uint32_t> longer(share.begin(), share.end());
  longer.push_back(roles.listed[10]);
  EXPECT_THROW(decode_lists(bytes, 1, longer, into), std::runtime_error);              // one vertex lost
  std::vector<std::uint32_t> swapped(share.begin(), share.end());
  std::swap(swapped[3], swapped[4]);
  EXPECT_THROW(decode_lists(bytes, 1, swapped, into), std::runtime_error);             // two out of order
  bytes.pop_back();
  EXPECT_THROW(decode_lists(bytes, 1, share, into), std::runtime_error);               // cut short
  // Class bits of another length than the list they classify.
  std::vector<std::vector<std::uint8_t>> classes(lists.size());
  for (std::uint32_t v : share) classes[v].assign(lists[v].senders.size(), kSampleV);
  std::vector<std::uint8_t> class_bytes = encode_classes(1, share, classes, PartFigures{});
  std::vector<std::vector<std::uint8_t>> got(lists.size());
  decode_classes(class_bytes, 1, share, lists, got);
  EXPECT_EQ(got[share[5]], classes[share[5]]);
  lists[share[5]].senders.push_back(VertexSender{});
  EXPECT_THROW(decode_classes(class_bytes, 1, share, lists, got), std::runtime_error);
}

}  // namespace
}  // namespace thrifty::gather
