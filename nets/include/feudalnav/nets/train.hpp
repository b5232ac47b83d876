// Training of the project's networks (nets/net.hpp) in libtorch. Samples stay
// with the caller (compact, in its own layout): a BatchFill callback writes a
// batch's float inputs on demand. Every trainer
//   - draws step k's batch from a generator seeded by (seed, k), so a run is
//     fixed by its seed and a resumed run continues exactly where it stopped;
//   - writes a checkpoint (weights, optimiser, momentum encoder, groups or
//     queue, step) every `checkpoint_every` steps when `checkpoint` is set,
//     and resumes from it when the file exists;
//   - reports (step, mean loss) every `report_every` steps.
// Results are fixed for a seed and a thread count (libtorch's CPU kernels
// split work statically).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "feudalnav/nets/net.hpp"

namespace fn::nets {

/// Writes rows.size() samples (the net's input size each, channel-major) to `out`.
using BatchFill = std::function<void(const std::vector<int>& rows, float* out)>;

struct TrainOptions {
  int steps = 200;             ///< optimiser steps
  int batch = 16;              ///< samples per step (drawn with replacement)
  double learning_rate = 1e-3; ///< Adam
  double weight_decay = 0;     ///< Adam's L2 term
  std::uint64_t seed = 1;      ///< fixes the batches drawn
  /// Called every `report_every` steps with (step, mean loss since the last call).
  std::function<void(int, double)> progress;
  int report_every = 50;
  std::string checkpoint;      ///< resume from / save to this file ("" = none)
  int checkpoint_every = 200;  ///< steps between checkpoints
  /// Called once before the first step with the step a checkpoint was taken after (0 = a fresh start).
  std::function<void(int)> resumed;
};

/// The generator of step `step`'s draws for a seed.
std::mt19937_64 step_generator(std::uint64_t seed, int step);

/// Trains `net` (kind waynet) to regress `targets` (count x 2, the click as
/// fractions of the image, in [0, 1]) from the samples `fill` writes, drawing
/// rows from `rows` (or all count samples when empty). Returns the mean loss
/// of the last report window.
double train_waynet(Net& net, int count, const BatchFill& fill, const std::vector<float>& targets,
                    const TrainOptions& options, const std::vector<int>& rows = {});

/// Same, with every sample in memory (n samples of the net's input size).
double train_waynet(Net& net, const std::vector<float>& inputs, const std::vector<float>& targets,
                    const TrainOptions& options);

/// How an encoder learns from positive pairs (two observations of one place,
/// no augmentations).
struct ContrastiveOptions {
  /// "smog": instance- plus group-level contrast with momentum grouping (SMoG, Pang et al. 2022);
  /// "moco": instance contrast against a queue of momentum-encoder keys (MoCo, He et al. 2020);
  /// "simple": InfoNCE within the batch, one encoder (the tests' quick trainer).
  std::string method = "smog";
  double temperature = 0.1;
  double momentum = 0.99;        ///< momentum encoder: theta_k = m theta_k + (1 - m) theta_q
  int groups = 128;              ///< smog: group features
  double group_momentum = 0.99;  ///< smog: momentum of the group features' update
  double group_weight = 0.5;     ///< smog: loss = w * group + (1 - w) * instance
  int queue = 4096;              ///< moco: keys kept as negatives
};

/// Trains `net` (kind encoder). Each step draws anchors from `anchors` (all
/// `count` samples when empty) and asks `positive(anchor, generator)` for a
/// positive of each.
double train_encoder(Net& net, int count, const BatchFill& fill,
                     const std::function<int(int, std::mt19937_64&)>& positive, const TrainOptions& options,
                     const ContrastiveOptions& contrastive, const std::vector<int>& anchors = {});

/// Same, with every sample in memory and one fixed positive per sample ("simple" InfoNCE).
double train_encoder(Net& net, const std::vector<float>& inputs, const std::vector<int>& positive,
                     const TrainOptions& options, double temperature = 0.1);

/// Trains `net` (kind bc) on windows of consecutive observations: each step
/// draws `options.batch` window starts from `starts` (frame indices whose next
/// window - 1 frames are of the same trajectory), runs the GRU from a zero
/// state along each window and scores every frame's choice against
/// `labels[frame]` (cross-entropy; a label < 0 is skipped).
double train_bc(Net& net, const BatchFill& fill, const std::vector<int>& labels, const std::vector<int>& starts,
                int window, const TrainOptions& options);

}  // namespace fn::nets
