#pragma once
// Artificial Bee Colony, Karaboga's canonical algorithm.
//
// Sources: D. Karaboga, "An idea based on honey bee swarm for numerical
// optimization", Tech. Rep. TR06, Erciyes University, 2005; D. Karaboga and
// B. Basturk, "A powerful and efficient algorithm for numerical function
// optimization: artificial bee colony (ABC) algorithm", J. Global Optimization
// 39:459-471, 2007.
//
// SN = colony/2 food sources. Each cycle: an employed phase (one neighbour per
// source), an onlooker phase (SN neighbours of sources drawn by roulette on
// fitness fit = 1/(1+f) for f >= 0, 1+|f| otherwise) and a scout phase (the
// source with the most failed trials, if above `limit`, is re-drawn uniformly).
// A neighbour changes one random dimension j: v_j = x_j + phi (x_j - x_kj),
// phi ~ U[-1, 1], k != i, clamped to the bounds; greedy selection keeps the
// better of v and x.
//
// Batch form: each phase's candidates are generated from the colony as it
// stands at the start of the phase and evaluated as one parallel batch; the
// greedy selections are then applied in bee order. (In the sequential
// original a later onlooker can already see an earlier onlooker's update.)
// Greedy selection compares objective values, which orders candidates exactly
// as the fitness does but without its rounding near f = 0.
//
// Defaults (preset "karaboga"): colony 40, limit = SN * D. Preset "ma2017"
// (Ma, Wu & Ding 2017): colony 20, limit 5. Explicit values override presets.
#include "../../core/optimizer.hpp"

namespace optbench {

[[nodiscard]] RegistryEntry<Optimizer> abc_optimizer_entry();

}  // namespace optbench
