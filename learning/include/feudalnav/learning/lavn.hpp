// Demonstration trajectories in the public LAVN layout (the LAVN dataset card, "LAVN /
// human navigation dataset format"):
//
//   <root>/Virtual/{Gibson,Matterport}/traj_<SCENE>/
//       worker_graph.json   rgb_00001.jpg ...   depth_00001.png ...
//
// worker_graph.json holds one "node<N>" object per frame (image paths, pose,
// the click and why), the start, the landmarks (right clicks), the actions and
// the scene name. The teleoperation tool, the scripted demonstrator and every
// training command go through this one reader and writer, so a trajectory of
// the published set loads exactly like one of ours.
//
// Depth files: a 16-bit PNG holds millimetres (what we write); an 8-bit image
// (the published set's JPEG) is read as value / 255 * kLavnDepthRange metres.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fn::learning {

/// Metres that an 8-bit depth image's 255 stands for (the simulator's range).
constexpr float kLavnDepthRange = 10.0f;

/// One frame of a trajectory: what was seen and where the operator clicked.
struct LavnFrame {
  int id = 0;                       ///< N of "node<N>" (and of rgb_<N>.jpg)
  std::string rgb_path;             ///< as written in the file ("img_path")
  std::string depth_path;           ///< "depth_path"
  Eigen::Vector3f location{0, 0, 0};///< Habitat world position (Y up)
  float orientation = 0.0f;         ///< yaw about +Y, radians
  float click_x = 0.0f, click_y = 0.0f;  ///< pixel on this frame's observation
  std::string reason;               ///< why the operator clicked there (may be empty)
};

/// A right click: a landmark pixel on frame `frame`.
struct LavnLandmark {
  float x = 0.0f, y = 0.0f;
  int frame = 0;
};

struct LavnTrajectory {
  std::string env_name;                      ///< the scene ("env_name")
  Eigen::Vector3f start_location{0, 0, 0};
  std::optional<Eigen::Vector3f> goal_location;  ///< null in the published set
  std::vector<LavnFrame> frames;             ///< in node order
  std::vector<LavnLandmark> landmarks;
  std::vector<std::string> actions;          ///< "move_forward", "turn_left", "turn_right", "stop"
  std::string directory;                     ///< the traj_<SCENE> directory it was read from
};

/// An observation read back from a trajectory.
struct LavnImages {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3, RGB
  std::vector<float> depth;       ///< width * height metres
};

/// "traj_<scene>" for a scene name, with characters unsafe in a file name replaced.
std::string trajectory_dir_name(const std::string& scene);

/// Reads and checks <dir>/worker_graph.json: every node's fields present and
/// typed, node ids unique, landmarks on existing frames, actions known, image
/// files present. Throws std::runtime_error naming the file and what is wrong.
LavnTrajectory read_trajectory(const std::string& dir);

/// Writes <dir>/worker_graph.json (atomically: a temporary file, then rename).
void write_worker_graph(const LavnTrajectory& trajectory, const std::string& dir);

/// The trajectory directories under `root`: <root>/Virtual/*/traj_* ({Gibson,Matterport} in the published set),
/// or <root>/traj_*, or `root` itself when it holds a worker_graph.json; sorted.
/// Directories without worker_graph.json (an interrupted collection) are skipped.
std::vector<std::string> find_trajectories(const std::string& root);

/// The resolved image paths of a frame: relative paths are taken from the
/// trajectory directory, and an absolute path that does not exist (the
/// published set's paths are the authors') falls back to its file name there.
std::string frame_rgb_file(const LavnTrajectory& t, const LavnFrame& f);
std::string frame_depth_file(const LavnTrajectory& t, const LavnFrame& f);

/// Decodes frame `index`'s RGB and depth; throws naming the file if one is
/// missing, unreadable, or of a size other than the other's.
LavnImages load_frame(const LavnTrajectory& t, std::size_t index);

/// Writes one frame's images as rgb_<id>.jpg (JPEG `quality`) and
/// depth_<id>.png (16-bit millimetres) into `dir`, and fills the frame's paths
/// (relative file names).
void write_frame_images(const std::string& dir, LavnFrame& frame, int width, int height, const std::uint8_t* rgb,
                        const float* depth, int quality = 90);

}  // namespace fn::learning
