// Evaluation of the learned parts on held-out demonstrations: encoder
// features against ground-truth geodesic distance (Spearman), alpha against
// the keypoint clusters, WayNet clicks against the demonstrator's; and the
// pictures of the paper's figures. Ground truth (poses, the house) is used
// here to judge, never by the agent.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "feudalnav/actors/agent/memory_proxy_map.hpp"
#include "feudalnav/nets/net.hpp"
#include "feudalnav/learning/dataset.hpp"

namespace fn::learning {

/// Encoder features of every frame (set at the encoder's input size): size() x D.
std::vector<float> encode_frames(const nets::Net& encoder, const FrameSet& set);

/// The memory proxy map the high-level manager would have drawn at each frame
/// of each trajectory (after adding that frame), resized like the agent's
/// input, into `set.map`. `features` from encode_frames on the same frames.
void build_maps(FrameSet& set, const std::vector<float>& features, int dims, const agent::MpmConfig& config);

/// Pairwise ground-truth geodesic distances (metres) between the frames
/// `frames` (indices into the set) of one trajectory, row-major.
std::vector<float> geodesic_matrix(const FrameSet& set, const std::vector<int>& frames);

/// Pairwise feature MSE for the same frames.
std::vector<float> feature_matrix(const std::vector<float>& features, int dims, const std::vector<int>& frames);

/// Spearman's rank correlation of two equally long samples (average ranks for ties).
double spearman(const std::vector<float>& a, const std::vector<float>& b);

/// Every `stride`-th frame of trajectory `t` (at most `max_frames`).
std::vector<int> trajectory_frames(const FrameSet& set, int t, int max_frames);

/// Writes matrices side by side as a PNG (viridis, each scaled to its own
/// range, dark = near), with a title over each. Throws naming the file.
void write_matrices_png(const std::string& file, const std::vector<std::vector<float>>& matrices, int n,
                        const std::vector<std::string>& titles);

/// WayNet's predicted clicks (fractions of the image) for `rows`.
std::vector<float> predict_clicks(const nets::Net& waynet, const FrameSet& set, const std::vector<int>& rows);

/// The worker grid's six cells as confusion-matrix indices: agent::grid_choice + 1
/// (0 = bottom middle, "no action"; 1-3 the top row left to right; 4, 5 turn left, right).
constexpr int kGridCells = 6;
int cell_index(float x, float y, int width, int height);
const char* cell_name(int index);

struct ClickScore {
  double mean_px = 0, median_px = 0;  ///< error in pixels of the observation
  double same_cell = 0;               ///< share in the demonstrator's worker-grid cell
  int samples = 0;
  /// cells[demonstrated][predicted]: frames by the demonstrator's cell and the predicted one (cell_index).
  std::array<std::array<int, kGridCells>, kGridCells> cells{};
};
ClickScore score_clicks(const FrameSet& set, const std::vector<int>& rows, const std::vector<float>& predicted);

/// The cell confusion as a Markdown table (rows: demonstrated, columns: predicted, % of the row).
std::string cell_confusion_markdown(const ClickScore& score);

/// The qualitative figure: `rows`' observations (RGB planes of the set,
/// enlarged) with the worker grid, the demonstrated click (green) and the
/// predicted one (red), tiled `columns` wide. Throws naming the file.
void write_clicks_png(const std::string& file, const FrameSet& set, const std::vector<int>& rows,
                      const std::vector<float>& predicted, int columns, const std::string& title);

}  // namespace fn::learning
