// `feudalnav teleop SCENE`: the paper's teleoperation interface in an
// OpenCV window. The observation is shown with the worker grid; a left click
// is "go there" (the grid cell's actions), a right click marks a landmark;
// keys: s = stop (ends the trajectory), u = undo the last click, q or Esc =
// save and quit. The trajectory goes to OUT in the LAVN layout
// (learning/src/teleop_session.cpp does the recording).
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/learning/teleop_session.hpp"

namespace fn::tools {
namespace {

constexpr int kHud = 56;  ///< pixels of status text under the observation

struct Window {
  learning::TeleopSession* session;
  std::string last;  ///< what the last input did
};

cv::Mat draw(const Window& w) {
  const auto& s = *w.session;
  const auto& o = s.observation();
  cv::Mat canvas(o.height + kHud, o.width, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat view = canvas(cv::Rect(0, 0, o.width, o.height));
  cv::cvtColor(cv::Mat(o.height, o.width, CV_8UC3, const_cast<std::uint8_t*>(o.rgb.data())), view, cv::COLOR_RGB2BGR);
  const cv::Scalar grid(255, 255, 255);
  const int x0 = int(0.4 * o.width), x1 = int(0.6 * o.width), y0 = int(0.8 * o.height);
  cv::line(view, {x0, 0}, {x0, o.height}, grid, 1, cv::LINE_AA);
  cv::line(view, {x1, 0}, {x1, o.height}, grid, 1, cv::LINE_AA);
  cv::line(view, {0, y0}, {o.width, y0}, grid, 1, cv::LINE_AA);
  for (const auto& m : s.pending_landmarks())
    cv::drawMarker(view, {int(m.x), int(m.y)}, {0, 220, 255}, cv::MARKER_STAR, 18, 2, cv::LINE_AA);
  const auto& t = s.trajectory();
  char status[200];
  std::snprintf(status, sizeof status, "frames %zu  actions %zu (%d left)  landmarks %zu (+%zu on this view)%s", t.frames.size(),
                t.actions.size(), s.actions_left(), t.landmarks.size(), s.pending_landmarks().size(),
                s.finished() ? "  FINISHED: q to save and quit" : "");
  cv::putText(canvas, status, {8, o.height + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {230, 230, 230}, 1, cv::LINE_AA);
  cv::putText(canvas, "left click: go there   right click: landmark   s: stop   u: undo   q: save and quit   " + w.last,
              {8, o.height + 44}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {170, 200, 255}, 1, cv::LINE_AA);
  return canvas;
}

void on_mouse(int event, int x, int y, int, void* data) {
  auto& w = *static_cast<Window*>(data);
  if (y >= w.session->height()) return;  // the status bar
  if (event == cv::EVENT_LBUTTONDOWN) {
    std::string taken;
    for (const auto& a : w.session->click(float(x), float(y))) taken += (taken.empty() ? "" : ", ") + a;
    w.last = taken.empty() ? "(no action)" : taken;
  } else if (event == cv::EVENT_RBUTTONDOWN) {
    w.session->landmark(float(x), float(y));
    w.last = "landmark";
  }
}

/// True when a Unix socket at `path` accepts a connection (a leading '@' is
/// Linux's abstract namespace, where X servers listen too).
bool socket_answers(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof addr.sun_path) return false;
  std::memcpy(addr.sun_path, path.data(), path.size());
  if (path[0] == '@') addr.sun_path[0] = '\0';
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), socklen_t(offsetof(sockaddr_un, sun_path) + path.size())) == 0;
  ::close(fd);
  return ok;
}

/// Why no window can open here, or "" when one may. OpenCV's Qt backend aborts
/// the process without a display, before any exception, so look first: a Qt
/// platform chosen by the user, WAYLAND_DISPLAY, or DISPLAY, and for a local X
/// display (":N") a server answering on its socket.
std::string display_problem() {
  for (const char* set_by_user : {"QT_QPA_PLATFORM", "WAYLAND_DISPLAY"})
    if (const char* v = std::getenv(set_by_user); v && *v) return "";
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return "DISPLAY is not set";
  const std::string d = display;
  if (d[0] != ':') return "";  // host:N: only Qt's own connection can tell
  const std::string number = d.substr(1, d.find('.') == std::string::npos ? std::string::npos : d.find('.') - 1);
  const std::string socket = "/tmp/.X11-unix/X" + number;
  if (!socket_answers(socket) && !socket_answers("@" + socket)) return "no X server answers on DISPLAY " + d;
  return "";
}

int run_teleop(const std::vector<std::string>& argv) {
  std::string scene, out, screenshot;
  int width = 640, height = 480, max_actions = 500;
  std::uint64_t seed = 1;
  auto app = cli::make_app("teleop",
                           "Teleoperation: drive the agent through SCENE by clicking on its observation (left: go\n"
                           "there through the worker grid; right: landmark; s: stop; u: undo; q/Esc: save and quit).\n"
                           "Records a LAVN trajectory in OUT. Needs a display (X11; Xvfb works).");
  app->add_option("scene", scene, "scene spec, e.g. gen:train/0")->required();
  cli::out(*app, out, "trajectory directory (default data/teleop/Virtual/FeudalNav/traj_<scene>)");
  cli::integer(*app, "--width", width, "image width")->capture_default_str();
  cli::integer(*app, "--height", height, "image height")->capture_default_str();
  cli::integer(*app, "--max-actions", max_actions, "action budget")->capture_default_str();
  cli::seed(*app, seed, "fixes the start pose");
  app->add_option("--screenshot", screenshot, "write the window's last picture to this PNG on quit");
  return cli::run("teleop", *app, argv, [&] {
    if (out.empty()) {
      std::string name = scene.rfind("gen:", 0) == 0 ? scene.substr(4) : std::filesystem::path(scene).stem().string();
      out = "data/teleop/Virtual/FeudalNav/" + learning::trajectory_dir_name(name);
    }
    if (const std::string why = display_problem(); !why.empty())
      throw std::runtime_error("cannot open a window: " + why + " (start one, e.g. `Xvfb :99 &` and DISPLAY=:99)");
    learning::TeleopSession session(scene, out, seed, width, height, max_actions);
    Window w{&session, ""};
    const std::string title = "feudalnav teleop " + scene;
    try {
      cv::namedWindow(title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);  // no toolbar: the image is the window
    } catch (const cv::Exception& e) {
      throw std::runtime_error("cannot open a window (is DISPLAY set? Xvfb works): " + std::string(e.what()).substr(0, 120));
    }
    cv::setMouseCallback(title, on_mouse, &w);
    cv::Mat last;
    for (;;) {
      last = draw(w);
      cv::imshow(title, last);
      const int key = cv::waitKey(30);
      if (key == 'q' || key == 27) break;
      if (key == 's') session.stop(), w.last = "stop";
      if (key == 'u') w.last = session.undo() ? "undone" : "nothing to undo";
    }
    cv::destroyAllWindows();
    if (!screenshot.empty() && !cv::imwrite(screenshot, last)) throw std::runtime_error(screenshot + ": cannot write PNG");
    const auto& t = session.trajectory();
    if (t.frames.empty()) {
      std::cout << "teleop: no clicks, nothing saved\n";
      return 0;
    }
    session.save();
    std::cout << "teleop: " << t.frames.size() << " frames, " << t.actions.size() << " actions, " << t.landmarks.size()
              << " landmarks -> " << out << "\n";
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("teleop", "drive the agent by clicking on its view and record a LAVN trajectory", run_teleop);
}  // namespace fn::tools
