// Training of the project's networks (nets/net.hpp) in libtorch, on samples
// held in memory: WayNet by regression of the click pixel, an encoder by
// contrastive learning over given positive pairs. Deterministic for a seed
// (one intra-op thread). The learning pipeline (demonstrations, clusters,
// SMoG-style grouping) builds on these; the tests use them to train tiny
// models on rendered frames so that every learned graph runs end to end.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "feudalnav/nets/net.hpp"

namespace fn::nets {

struct TrainOptions {
  int steps = 200;             ///< optimiser steps
  int batch = 16;              ///< samples per step (drawn with replacement)
  double learning_rate = 1e-3; ///< Adam
  std::uint64_t seed = 1;      ///< fixes the batches drawn
  /// Called every `report_every` steps with (step, mean loss since the last call).
  std::function<void(int, double)> progress;
  int report_every = 50;
};

/// Trains `net` (kind waynet) to regress `targets` (n x 2, click pixel as
/// fractions of the image, in [0, 1]) from `inputs` (n samples of the net's
/// input size). Returns the mean loss of the last report_every steps.
double train_waynet(Net& net, const std::vector<float>& inputs, const std::vector<float>& targets,
                    const TrainOptions& options);

/// Trains `net` (kind encoder) with InfoNCE: sample i and sample positive[i]
/// are two observations of the same place; the other samples of the batch
/// are negatives. `temperature` scales the cosine similarities.
double train_encoder(Net& net, const std::vector<float>& inputs, const std::vector<int>& positive,
                     const TrainOptions& options, double temperature = 0.1);

}  // namespace fn::nets
