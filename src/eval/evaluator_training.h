#pragma once
// Training the MotionCLIP evaluator on the train split (paper Sec. 5.2, Table 5: AdamW, lr 1e-4,
// weight decay 1e-4, batch 32): each batch mixes pairs (the concatenated motion of both segments
// against "text_1, text_2") and single clips (against their text), so the evaluator scores both
// whole streams and single segments. Texts are drawn among each segment's phrasings.
// Resumable: the batch of step s depends only on (seed, s), and the folder keeps the optimizer.
//   EVAL_DIR/evaluator.json, evaluator.safetensors   the evaluator (see motion_clip.h)
//   EVAL_DIR/optimizer.pt, train_state.json           to resume
//   EVAL_DIR/loss.tsv                                 "step<TAB>loss", one line per step
#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "eval/motion_clip.h"

namespace pcmdm {

struct EvaluatorTrainingOptions {
  MotionClipConfig config;  // feature_dim and max_frames are taken from the data
  int steps = 3000;         // total, counting the steps of a resumed run
  int batch = 32;
  double lr = 1e-4, weight_decay = 1e-4;
  double pair_fraction = 0.5;  // share of pairs in a batch (the rest: single clips)
  int checkpoint_every = 250;
  uint64_t seed = 0;
  torch::Device device = torch::kCPU;
};

// An evaluator for `data` (vocabulary from all its texts, normalisation from its train split),
// randomly initialised.
MotionClipEvaluator new_evaluator(const Dataset& data, const MotionClipConfig& config, uint64_t seed);

class EvaluatorTrainer {
 public:
  // With `resume`, continues from the state in out_dir (BadInput when there is none).
  EvaluatorTrainer(const Dataset& data, std::string out_dir, EvaluatorTrainingOptions options, bool resume);
  ~EvaluatorTrainer();

  double step();           // one optimisation step; returns its loss
  void save_checkpoint();  // evaluator, optimizer, state and loss log, atomically each
  int steps_done() const { return step_; }
  int total_steps() const { return options_.steps; }
  MotionClipEvaluator& evaluator() { return evaluator_; }

 private:
  struct Batch {
    std::vector<torch::Tensor> motions;  // normalised [T_i, D]
    std::vector<std::string> texts, keys;
  };
  Batch draw_batch(int step) const;

  const Dataset& data_;
  std::string out_dir_;
  EvaluatorTrainingOptions options_;
  MotionClipEvaluator evaluator_;
  std::unique_ptr<torch::optim::AdamW> optimizer_;
  std::vector<const Sample*> pairs_, clips_;
  std::vector<std::pair<int, double>> losses_;
  int step_ = 0;
};

// R-precision top-1/2/3 (pools of 32, identical texts counted once) of the evaluator on the
// pairs and on the clips of one split, their canonical texts: {"pairs": {"count", "top1", "top2",
// "top3"}, "clips": {...}}. Samples are shuffled by `seed` before pooling.
nlohmann::json evaluate_retrieval(MotionClipEvaluator& evaluator, const Dataset& data, Split split, uint64_t seed = 0);

// "text_1, text_2, ..." of a sample's canonical texts (what pairs are scored against).
std::string joined_text(const Sample& sample);

}  // namespace pcmdm
