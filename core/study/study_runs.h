#pragma once
// The runs of a study, each computable alone: run k depends on (the definition, k) only, never
// on runs 0..k-1, so it is the same however the runs are split across threads or shards.
//
// Run k = (g * S + s) * R + r (study_definition.h) takes
//   grid point g:  the grids' points in mixed radix, the first grid outermost; within a crossed
//                  grid its parameters likewise (the last varies fastest); a zipped grid's
//                  parameters all take their g_i-th values.
//   sample s:      for each sampled parameter p, Q_p(u) (distribution.h) with
//                    random:           u = unit(word(key(seed, "value", p), s))
//                    latin-hypercube:  u = (pi_p(s) + unit(word(key(seed, "value", p), s))) / S
//                  where pi_p = PermuteIndex(key(seed, "stratum", p), S, .) puts each of the S
//                  samples in its own stratum [i / S, (i + 1) / S) of every parameter
//                  (counter_random.h for key, word, unit).
//   replicate r:   for each seed parameter q (q = "" for the run seed),
//                    PermuteIndex(key(seed, "seed", q), 2^53, s * R + r)
//
// The values depend on s and the seeds on (s, r), not on g: every grid point sees the same
// samples and the same noise (common random numbers), so grid points are compared on equal
// terms and the Latin hypercube is one design of S samples, not split across grid points. Seeds
// are distinct for distinct (s, r), being a permutation's values, and below 2^53 so that they
// pass exactly through a diagram parameter, which is a double.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/study/study_definition.h"

namespace blocksim {

struct RunPoint {
  int index = 0;
  int grid_point = 0;  // g
  int sample = 0;      // s
  int replicate = 0;   // r
  // The grids' parameters in file order, then the sampled ones.
  std::vector<std::pair<std::string, double>> values;
  // The seed parameters, in file order.
  std::vector<std::pair<std::string, std::uint64_t>> seeds;
  // With <seeds> that names no parameter: the run seed (<simulation seed>, --seed).
  std::optional<std::uint64_t> run_seed;

  bool operator==(const RunPoint&) const = default;
};

// G, S and R; runs = G * S * R.
struct StudyShape {
  int grid_points = 1;
  int samples = 1;
  int replicates = 1;
  int runs() const { return grid_points * samples * replicates; }
};

// These check the definition (CheckStudy) and throw its problem.
StudyShape Shape(const StudyDefinition& study);
int RunCount(const StudyDefinition& study);
// Also throws for k outside [0, RunCount(study)).
RunPoint StudyRun(const StudyDefinition& study, int k);

}  // namespace blocksim
