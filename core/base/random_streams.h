// Every random stream of the project, named once, with the key that derives its generator's seed
// from the seed of its run (`train.seed`) or of its evaluation (`--seed`). Keeping them in one
// list is what keeps two streams that are meant to be independent from sharing a key.
//
// Two kinds, one function each:
//   a stream of the whole run (one generator that lives as long as the run and is checkpointed):
//     seed ^ key, which the generator's splitmix64 seeding spreads over its state;
//   a stream of items (one generator per scene, mission or episode, so that an item's draws do not
//     depend on which items came before it): splitmix64 of seed ^ key * 2^64/phi ^ index * c.
// Both forms, and every key below, are what the published curves and evaluations were computed
// with: changing one changes every number drawn from it (data/regression, docs/results.md).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace sdnav::base {

struct RandomStream {
  std::string_view name;
  std::uint64_t key;
};

// Streams of a whole run.
inline constexpr RandomStream kWorldStream{"world", 0};  // training's scenes, tasks and refreshes
inline constexpr RandomStream kInitStream{"init", 0x9e3779b97f4a7c15ULL};            // network initialisers
inline constexpr RandomStream kExploreStream{"explore", 0xbf58476d1ce4e5b9ULL};      // exploration noise
inline constexpr RandomStream kSmoothingStream{"smoothing", 0x94d049bb133111ebULL};  // TD3's target smoothing
inline constexpr RandomStream kReplayStream{"replay", 0xd6e8feb86659fd93ULL};        // minibatch sampling
inline constexpr RandomStream kBenchActionsStream{"bench_actions", 0x5eedULL};      // `sdnav bench env`'s actions

// Streams of items.
inline constexpr RandomStream kSceneStream{"scene", 1};      // an evaluation's obstacle field, per scene
inline constexpr RandomStream kTaskStream{"task", 2};        // an evaluation's start and goal, per mission
inline constexpr RandomStream kRefreshStream{"refresh", 3};  // an evaluation's refreshes, per mission
inline constexpr RandomStream kHelperStream{"helper", 4};    // train.helper's draw, per episode

inline constexpr std::array kRandomStreams{kWorldStream,        kInitStream,  kExploreStream, kSmoothingStream,
                                           kReplayStream,       kBenchActionsStream, kSceneStream, kTaskStream,
                                           kRefreshStream,      kHelperStream};

constexpr bool keys_are_distinct() {
  for (std::size_t i = 0; i < kRandomStreams.size(); ++i)
    for (std::size_t j = i + 1; j < kRandomStreams.size(); ++j)
      if (kRandomStreams[i].key == kRandomStreams[j].key) return false;
  return true;
}
static_assert(keys_are_distinct(), "two random streams share a key");

// The seed of a whole-run stream's generator.
constexpr std::uint64_t stream_seed(std::uint64_t seed, RandomStream stream) { return seed ^ stream.key; }
// The seed of item `index`'s generator in a stream of items.
std::uint64_t item_seed(std::uint64_t seed, RandomStream stream, std::uint64_t index);

}  // namespace sdnav::base
