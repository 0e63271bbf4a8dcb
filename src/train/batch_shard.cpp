#include "train/batch_shard.h"

#include "util/error.h"

namespace pcmdm {

RowRange shard_rows(int64_t rows, int rank, int world_size) {
  if (world_size < 1 || rank < 0 || rank >= world_size || rows % world_size != 0)
    fail_internal("shard_rows: " + std::to_string(rows) + " rows over " + std::to_string(world_size) + " ranks (rank " +
                  std::to_string(rank) + ")");
  const int64_t per_rank = rows / world_size;
  return {rank * per_rank, (rank + 1) * per_rank};
}

StepShard shard_step(const TrainingSet& set, const BatchPlan& plan, const StepDraws& global, int rank, int world_size) {
  const RowRange rows = shard_rows(plan.rows(), rank, world_size);
  StepShard s;
  s.batch = set.materialise(plan, rows.begin, rows.end);
  // Pair rows are in row order, so this rank's pairs are one run of the global pair list.
  int64_t pair_begin = 0;
  while (pair_begin < int64_t(plan.pair_rows.size()) && plan.pair_rows[size_t(pair_begin)] < rows.begin) ++pair_begin;
  const int64_t pairs = s.batch.second.rows(), global_pairs = int64_t(plan.pair_rows.size());

  s.draws.torch_seed = global.torch_seed;
  s.draws.t = global.t.slice(0, rows.begin, rows.end);
  s.draws.keep_text_first = global.keep_text_first.slice(0, rows.begin, rows.end);
  s.draws.keep_text_second = global.keep_text_second.slice(0, pair_begin, pair_begin + pairs);
  // Noise frames beyond this rank's longest segment fall on the global batch's padding.
  s.draws.noise_first =
      global.noise_first.slice(0, rows.begin, rows.end).slice(1, 0, s.batch.first.x0.size(1)).contiguous();
  if (pairs > 0)
    s.draws.noise_second = global.noise_second.slice(0, pair_begin, pair_begin + pairs)
                               .slice(1, 0, s.batch.second.x0.size(1))
                               .contiguous();
  s.second_weight = global_pairs > 0 ? double(pairs) * world_size / double(global_pairs) : 0.0;
  return s;
}

}  // namespace pcmdm
